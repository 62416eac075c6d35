#include "cli/model_curve.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "instrument/protocol_config.hpp"
#include "core/errors.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {

std::string data_dir() {
  if (const char* d = std::getenv("VEKTA_DATA_DIR"); d && *d) return d;
  return VEKTA_DATA_DIR;
}

std::string master_curve_path(const std::string& geometry, double lambda, const std::string& key) {
  char name[96];
  std::snprintf(name, sizeof name, "%s_lambda%g.curve.h5", geometry.c_str(), lambda);
  const std::filesystem::path dir = std::filesystem::path(data_dir()) / "model";
  const std::filesystem::path file = dir / name;
  if (std::filesystem::exists(file)) return file.string();
  std::vector<std::string> shipped;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().ends_with(".curve.h5")) shipped.push_back(e.path().filename().string());
  std::sort(shipped.begin(), shipped.end());
  std::string list;
  for (const std::string& f : shipped) list += (list.empty() ? "" : ", ") + f;
  char value[64];
  std::snprintf(value, sizeof value, "%s cell, lambda = %g", geometry.c_str(), lambda);
  throw InputError(key, "master curve", value,
                   "no shipped master curve " + file.string() + " (shipped: " + (list.empty() ? "none" : list) +
                       "); give --model with a protocol or a curve file");
}

ModelFromFile read_model_curve(const std::string& path) {
  const io::H5File h5(path, io::H5File::Mode::read_only);
  if (!h5.exists("/curve/capillary_number"))
    throw InputError(path, "/curve", "", "not a curve file written by vekta protocol");
  const instrument::ProtocolConfig p =
      instrument::parse_protocol(h5.read_string("/protocol/text"), path + ":/protocol/text");
  const std::vector<double> ca = h5.read_doubles("/curve/capillary_number");
  const std::vector<double> d = h5.read_doubles("/curve/D_xy_mean");
  const std::vector<double> ok = h5.read_doubles("/curve/converged");
  const std::vector<double> swollen = h5.read_doubles("/curve/swollen");
  std::vector<std::pair<double, double>> pts;
  for (size_t k = 0; k < ca.size(); ++k)
    if (ok[k] != 0.0 && swollen[k] == swollen[0]) pts.emplace_back(ca[k], d[k]);
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const auto& a, const auto& b) { return a.first == b.first; }),
            pts.end());
  if (pts.size() < 2)
    throw InputError(path, "/curve/converged", std::to_string(pts.size()) + " converged cases",
                     "a model needs at least 2 converged cases; rerun the protocol with a larger --t-max");
  std::vector<double> x, y;
  for (const auto& [c, v] : pts) {
    x.push_back(c);
    y.push_back(v);
  }
  const auto geometry = swollen[0] != 0.0 ? instrument::CellGeometry::swollen
                                          : instrument::CellGeometry::normal;
  return {instrument::ModelCurve(x, y, path),
          instrument::length_unit_um(geometry, p.model.length_unit), path};
}

std::vector<SimulatedCurves> read_simulated_curves(const std::string& path) {
  const io::H5File h5(path, io::H5File::Mode::read_only);
  for (const char* d : {"/curve/shear_stress_Pa", "/curve/G_s_uN_per_m", "/curve/EI_diffraction"})
    if (!h5.exists(d)) return {};
  const auto s = h5.read_doubles("/curve/shear_stress_Pa"), g = h5.read_doubles("/curve/G_s_uN_per_m");
  const auto swollen = h5.read_doubles("/curve/swollen"), ok = h5.read_doubles("/curve/converged");
  const auto d = h5.read_doubles("/curve/D_xy_mean"), ei = h5.read_doubles("/curve/EI_diffraction");
  std::map<std::pair<double, double>, SimulatedCurves> groups;  // (swollen, G_s), in that order
  for (size_t k = 0; k < s.size(); ++k) {
    if (ok[k] == 0.0) continue;
    SimulatedCurves& c = groups[{swollen[k], g[k]}];
    c.geometry = instrument::to_string(swollen[k] != 0.0 ? instrument::CellGeometry::swollen
                                                         : instrument::CellGeometry::normal);
    c.G_s_uN_per_m = g[k];
    c.D_xy_mean.source_path = path + ":/curve/D_xy_mean";
    c.EI_diffraction.source_path = path + ":/curve/EI_diffraction";
    const int line = static_cast<int>(k) + 1;
    c.D_xy_mean.points.push_back({s[k], d[k], std::nullopt, line});
    c.EI_diffraction.points.push_back({s[k], ei[k], std::nullopt, line});
  }
  std::vector<SimulatedCurves> out;
  for (auto& [key, c] : groups)
    if (c.D_xy_mean.points.size() >= 2) out.push_back(std::move(c));
  return out;
}

instrument::MeasuredCurve fitting_window(const instrument::MeasuredCurve& all, double lo, double hi,
                                         const std::string& path) {
  const std::string window = std::to_string(lo) + " " + std::to_string(hi);
  if (!(lo >= 0.0 && lo < hi)) throw InputError(path, "--stress-range", window, "needs 0 <= LO < HI (Pa)");
  instrument::MeasuredCurve in = all;
  in.points.clear();
  for (const auto& p : all.points)
    if (in_window(p, lo, hi)) in.points.push_back(p);
  if (in.points.size() < 2)
    throw InputError(path, "--stress-range", window, "fewer than two points of the curve lie in the fitting window");
  return in;
}

}  // namespace vekta::cli
