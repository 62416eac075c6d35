#include "cli/model_curve.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/errors.hpp"
#include "instrument/curve_table.hpp"
#include "instrument/protocol_config.hpp"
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
      if (e.path().filename().string().ends_with(".curve.h5"))
        shipped.push_back(e.path().filename().string());
  std::sort(shipped.begin(), shipped.end());
  std::string list;
  for (const std::string& f : shipped) list += (list.empty() ? "" : ", ") + f;
  char value[64];
  std::snprintf(value, sizeof value, "%s cell, lambda = %g", geometry.c_str(), lambda);
  throw InputError(key, "master curve", value,
                   "no shipped master curve " + file.string() +
                       " (shipped: " + (list.empty() ? "none" : list) +
                       "); give --model with a protocol or a curve file");
}

ModelFromFile read_model_curve(const std::string& path, instrument::ModelInterpolant interpolant) {
  const io::H5File h5(path, io::H5File::Mode::read_only);
  if (!h5.exists("/curve/capillary_number"))
    throw InputError(path, "/curve", "", "not a curve file written by vekta protocol");
  const instrument::ProtocolConfig p =
      instrument::parse_protocol(h5.read_string("/protocol/text"), path + ":/protocol/text");
  const std::vector<instrument::CurveRow> rows = instrument::read_curve_table(
      h5, path, {"capillary_number", "D_xy_mean", "converged", "swollen"});
  const double swollen = rows.empty() ? 0.0 : rows[0].swollen;  // the first case's geometry
  std::vector<std::pair<double, double>> pts;
  for (const instrument::CurveRow& row : rows)
    if (row.converged != 0.0 && row.swollen == swollen)
      pts.emplace_back(row.capillary_number, row.D_xy_mean);
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const auto& a, const auto& b) { return a.first == b.first; }),
            pts.end());
  if (pts.size() < 2)
    throw InputError(
        path, "/curve/converged", std::to_string(pts.size()) + " converged cases",
        "a model needs at least 2 converged cases; rerun the protocol with a larger --t-max");
  std::vector<double> x, y;
  for (const auto& [c, v] : pts) {
    x.push_back(c);
    y.push_back(v);
  }
  const auto geometry =
      swollen != 0.0 ? instrument::CellGeometry::swollen : instrument::CellGeometry::normal;
  return {instrument::ModelCurve(x, y, path, interpolant),
          instrument::length_unit_um(geometry, p.model.length_unit), path};
}

std::vector<SimulatedCurves> read_simulated_curves(const std::string& path) {
  const io::H5File h5(path, io::H5File::Mode::read_only);
  for (const char* d : {"/curve/shear_stress_Pa", "/curve/G_s_uN_per_m", "/curve/EI_diffraction"})
    if (!h5.exists(d)) return {};
  const std::vector<instrument::CurveRow> rows = instrument::read_curve_table(
      h5, path,
      {"shear_stress_Pa", "G_s_uN_per_m", "EI_diffraction", "D_xy_mean", "swollen", "converged"});
  std::map<std::pair<double, double>, SimulatedCurves> groups;  // (swollen, G_s), in that order
  for (size_t k = 0; k < rows.size(); ++k) {
    const instrument::CurveRow& row = rows[k];
    if (row.converged == 0.0) continue;
    SimulatedCurves& c = groups[{row.swollen, row.G_s_uN_per_m}];
    c.geometry = instrument::to_string(row.swollen != 0.0 ? instrument::CellGeometry::swollen
                                                          : instrument::CellGeometry::normal);
    c.G_s_uN_per_m = row.G_s_uN_per_m;
    c.D_xy_mean.source_path = path + ":/curve/D_xy_mean";
    c.EI_diffraction.source_path = path + ":/curve/EI_diffraction";
    const int line = static_cast<int>(k) + 1;
    c.D_xy_mean.points.push_back({row.shear_stress_Pa, row.D_xy_mean, std::nullopt, line});
    c.EI_diffraction.points.push_back(
        {row.shear_stress_Pa, row.EI_diffraction, std::nullopt, line});
  }
  std::vector<SimulatedCurves> out;
  for (auto& [key, c] : groups)
    if (c.D_xy_mean.points.size() >= 2) out.push_back(std::move(c));
  return out;
}

instrument::MeasuredCurve fitting_window(const instrument::MeasuredCurve& all, double lo, double hi,
                                         const std::string& path) {
  const std::string window = std::to_string(lo) + " " + std::to_string(hi);
  if (!(lo >= 0.0 && lo < hi))
    throw InputError(path, "--stress-range", window, "needs 0 <= LO < HI (Pa)");
  instrument::MeasuredCurve in = all;
  in.points.clear();
  for (const auto& p : all.points)
    if (in_window(p, lo, hi)) in.points.push_back(p);
  if (in.points.size() < 2)
    throw InputError(path, "--stress-range", window,
                     "fewer than two points of the curve lie in the fitting window");
  return in;
}

}  // namespace vekta::cli
