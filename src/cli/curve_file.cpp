#include "cli/curve_file.hpp"

#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {
namespace fs = std::filesystem;

std::string case_run_file(const std::string& curve_path, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "case_%03d.h5", index);
  return (fs::path(curve_path + ".cases") / name).string();
}

CurveFile read_curve_file(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path, "file", "", "no such curve file");
  const io::H5File h5(path, io::H5File::Mode::read_only);
  if (!h5.exists("/protocol/text") || !h5.exists("/curve/shear_stress_Pa"))
    throw InputError(path, "/curve", "", "not a curve file written by vekta protocol");
  CurveFile out;
  out.path = path;
  out.protocol =
      instrument::parse_protocol(h5.read_string("/protocol/text"), path + ":/protocol/text");
  const std::vector<instrument::Case> cases = instrument::expand_cases(out.protocol);
  const std::vector<instrument::CurveRow> rows = instrument::read_curve_table(
      h5, path,
      {"shear_stress_Pa", "D_xy_mean", "D_xy_p05", "D_xy_p95", "EI_diffraction", "converged"});
  if (rows.size() != cases.size())
    throw InputError(path, "/curve/shear_stress_Pa", std::to_string(rows.size()) + " rows",
                     "the stored protocol has " + std::to_string(cases.size()) + " cases");
  for (size_t k = 0; k < cases.size(); ++k) {
    if (rows[k].shear_stress_Pa != cases[k].shear_stress_Pa)
      throw InputError(path, "/curve/shear_stress_Pa", std::to_string(rows[k].shear_stress_Pa),
                       "differs from case " + std::to_string(k) + " of the stored protocol");
    out.cases.push_back({cases[k], rows[k], case_run_file(path, cases[k].index)});
  }
  return out;
}

}  // namespace vekta::cli
