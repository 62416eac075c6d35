#include "cli/fit.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "instrument/curve_csv.hpp"
#include "instrument/fit.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"
#include "io/errors.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {
namespace fs = std::filesystem;
namespace {

struct Model {
  instrument::ModelCurve curve;
  double length_um;   // l of Ca = l σ / G_s
  std::string file;   // the curve file it was read from
};

/// D_xy(Ca) from the converged cases of a curve file written by `vekta protocol`.
Model read_model(const std::string& path) {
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

/// The model file of `--model`: a curve file as given, or the cached sweep of a protocol.
std::string model_file(const FitOptions& opt) {
  if (fs::path(opt.model_path).extension() != ".toml") return opt.model_path;
  const instrument::ProtocolConfig p = instrument::load_protocol(opt.model_path);
  instrument::ProtocolRunOptions ro;
  ro.output_path = p.name + ".curve.h5";  // cases are reused on a second fit: no simulation
  ro.quiet = opt.quiet || opt.json;
  instrument::run_protocol(p, ro);
  return ro.output_path;
}

nlohmann::json residuals_json(const instrument::FitResult& f) {
  nlohmann::json r = nlohmann::json::array();
  for (const auto& p : f.residuals)
    r.push_back({{"line", p.line}, {"shear_stress_Pa", p.shear_stress_Pa}, {"EI", p.EI},
                 {"capillary_number", p.capillary_number}, {"model", p.D_model},
                 {"residual", p.residual}, {"normalised", p.normalised}});
  return r;
}

}  // namespace

int run_fit_command(const FitOptions& opt) {
  const instrument::MeasuredCurve data = instrument::read_curve_csv(opt.csv_path);
  const Model model = read_model(model_file(opt));
  const instrument::FitResult f = instrument::fit_shear_modulus(data, model.curve, model.length_um);
  std::vector<double> stresses;
  for (const auto& p : data.points) stresses.push_back(p.shear_stress_Pa);
  const auto fitted = instrument::fitted_curve(f, model.curve, model.length_um, stresses);
  nlohmann::json j{{"status", "complete"},
                   {"model", model.file},
                   {"G_s_uN_per_m", f.G_s_uN_per_m},
                   {"ci95_uN_per_m", {f.ci_low_uN_per_m, f.ci_high_uN_per_m}},
                   {"ci_at_range_end", {f.ci_low_at_range_end, f.ci_high_at_range_end}},
                   {"admissible_range_uN_per_m", {f.range_low_uN_per_m, f.range_high_uN_per_m}},
                   {"weighted", f.weighted},
                   {"reduced_chi2", f.reduced_chi2},
                   {"residuals", residuals_json(f)}};
  nlohmann::json curve = nlohmann::json::array();
  for (size_t k = 0; k < stresses.size(); ++k)
    curve.push_back({{"shear_stress_Pa", stresses[k]},
                     {"EI", fitted[k] ? nlohmann::json(*fitted[k]) : nlohmann::json(nullptr)}});
  j["fitted_curve"] = curve;
  if (opt.per_point) {
    nlohmann::json pp = nlohmann::json::array();
    for (const auto& p : instrument::invert_per_point(data, model.curve, model.length_um))
      pp.push_back({{"line", p.line}, {"shear_stress_Pa", p.shear_stress_Pa}, {"EI", p.EI},
                    {"inside", p.inside},
                    {"G_s_uN_per_m", p.inside ? nlohmann::json(p.G_s_uN_per_m) : nlohmann::json(nullptr)},
                    {"ci95_uN_per_m", p.inside ? nlohmann::json{p.low_uN_per_m, p.high_uN_per_m}
                                               : nlohmann::json(nullptr)}});
    j["per_point"] = pp;
  }
  if (opt.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "G_s = " << f.G_s_uN_per_m << " µN/m, 95 % interval [" << f.ci_low_uN_per_m << ", "
              << f.ci_high_uN_per_m << "] (reduced chi2 " << f.reduced_chi2 << "); model "
              << model.file << "\n";
  }
  return kExitOk;
}

}  // namespace vekta::cli
