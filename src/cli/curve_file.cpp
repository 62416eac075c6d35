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
  out.protocol = instrument::parse_protocol(h5.read_string("/protocol/text"), path + ":/protocol/text");
  const std::vector<instrument::Case> cases = instrument::expand_cases(out.protocol);
  auto column = [&](const std::string& name, bool required) {
    const std::string d = "/curve/" + name;
    if (!h5.exists(d)) {
      if (required) throw InputError(path, d, "", "missing from the curve table");
      return std::vector<double>(cases.size(), 0.0);
    }
    std::vector<double> v = h5.read_doubles(d);
    if (v.size() != cases.size())
      throw InputError(path, d, std::to_string(v.size()) + " rows",
                       "the stored protocol has " + std::to_string(cases.size()) + " cases");
    return v;
  };
  const auto s = column("shear_stress_Pa", true), d = column("D_xy_mean", true),
             lo = column("D_xy_p05", true), hi = column("D_xy_p95", true),
             ei = column("EI_diffraction", true), ok = column("converged", true),
             nb = column("mesh_points", false), wall = column("wall_seconds", false),
             period = column("period_s", false), tt = column("tank_treading_Hz", false);
  for (size_t k = 0; k < cases.size(); ++k) {
    if (s[k] != cases[k].shear_stress_Pa)
      throw InputError(path, "/curve/shear_stress_Pa", std::to_string(s[k]),
                       "differs from case " + std::to_string(k) + " of the stored protocol");
    out.cases.push_back({cases[k], d[k], lo[k], hi[k], ei[k], period[k], tt[k], wall[k], ok[k] != 0.0,
                         static_cast<int>(nb[k]), case_run_file(path, cases[k].index)});
  }
  return out;
}

}  // namespace vekta::cli
