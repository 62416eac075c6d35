#include "cli/export.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/curve_file.hpp"
#include "core/errors.hpp"
#include "io/h5file.hpp"
#include "io/xdmf.hpp"

namespace vekta::cli {
namespace {

bool is_curve_file(const std::string& path) {
  try {
    const io::H5File h5(path, io::H5File::Mode::read_only);
    return h5.exists("/curve") && h5.exists("/protocol/text");
  } catch (const std::runtime_error&) {
    return false;  // not HDF5 at all: export_xdmf says so
  }
}

/// The run files named by one input: itself, or the case files a curve file points to.
std::vector<std::string> run_files(const std::string& input) {
  if (!is_curve_file(input)) return {input};
  std::vector<std::string> out;
  for (const CurveCase& c : read_curve_file(input).cases) out.push_back(c.run_file);
  return out;
}

}  // namespace

int run_export_command(const ExportOptions& opt) {
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& input : opt.inputs)
    for (const std::string& run : run_files(input)) {
      const io::XdmfExport x = io::export_xdmf(run);
      files.push_back({{"run_file", run},
                       {"xdmf", x.xdmf_path},
                       {"frames", x.frames},
                       {"points", x.points},
                       {"cells", x.cells},
                       {"fields", x.fields}});
      if (!opt.json && !opt.quiet)
        std::cout << x.xdmf_path << ": " << x.frames << " frames, " << x.points << " points, "
                  << x.cells << " quadrilaterals\n";
    }
  if (opt.json)
    std::cout << nlohmann::json{{"status", "complete"}, {"files", files}}.dump(2) << "\n";
  return kExitOk;
}

std::string write_xdmf_after_run(const std::string& run_file) {
  // A reused case is unchanged since its XDMF was written (the XDMF is written last).
  const std::string xdmf = io::xdmf_path(run_file);
  std::error_code ec;
  if (std::filesystem::exists(xdmf, ec) &&
      std::filesystem::last_write_time(xdmf, ec) >=
          std::filesystem::last_write_time(run_file, ec) &&
      !ec)
    return xdmf;
  try {
    return io::export_xdmf(run_file).xdmf_path;
  } catch (const InputError& e) {
    std::cerr << "vekta: warning: no XDMF written: " << e.what() << "\n";
    return "";
  }
}

}  // namespace vekta::cli
