#include "cli/fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/export.hpp"
#include "cli/model_curve.hpp"
#include "core/errors.hpp"
#include "instrument/curve_csv.hpp"
#include "instrument/fit.hpp"
#include "instrument/lorca_parameters.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"

namespace vekta::cli {
namespace fs = std::filesystem;
namespace {

/// The model file of `--model`: a curve file as given, or the cached sweep of a protocol.
std::string model_file(const FitOptions& opt) {
  if (fs::path(opt.model_path).extension() != ".toml") return opt.model_path;
  const instrument::ProtocolConfig p = instrument::load_protocol(opt.model_path);
  instrument::ProtocolRunOptions ro;
  ro.output_path = p.name + ".curve.h5";  // cases are reused on a second fit: no simulation
  ro.quiet = opt.quiet || opt.json;
  for (const instrument::CaseResult& r : instrument::run_protocol(p, ro))
    if (fs::exists(r.run_file)) write_xdmf_after_run(r.run_file);
  return ro.output_path;
}

/// A number, or null when it is not finite (an unbounded interval end, no interval at all).
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json residuals_json(const instrument::FitResult& f) {
  nlohmann::json r = nlohmann::json::array();
  for (const auto& p : f.residuals)
    r.push_back({{"line", p.line},
                 {"shear_stress_Pa", p.shear_stress_Pa},
                 {"EI", p.EI},
                 {"capillary_number", p.capillary_number},
                 {"model", p.D_model},
                 {"residual", p.residual},
                 {"normalised", p.normalised}});
  return r;
}

nlohmann::json lb_json(const instrument::LineweaverBurkFit& f) {
  const auto ci = [](const instrument::Estimate& e) {
    return nlohmann::json{finite_or_null(e.low), finite_or_null(e.high)};
  };
  return {{"points", f.points},
          {"weighted", f.weighted},
          {"EI_max", finite_or_null(f.EI_max.value)},
          {"EI_max_ci95", ci(f.EI_max)},
          {"SS_half_Pa", finite_or_null(f.SS_half_Pa.value)},
          {"SS_half_ci95_Pa", ci(f.SS_half_Pa)},
          {"SS_half_over_EI_max_Pa", finite_or_null(f.SS_half_over_EI_max_Pa.value)},
          {"SS_half_over_EI_max_ci95_Pa", ci(f.SS_half_over_EI_max_Pa)},
          {"residual_sd", finite_or_null(f.residual_sd)},
          {"reduced_chi2", finite_or_null(f.reduced_chi2)},
          {"r_squared", finite_or_null(f.r_squared)},
          {"at_search_end", f.at_search_end}};
}

/// Both Lineweaver-Burk forms of one curve; an `error` instead when it has too few points.
nlohmann::json lorca_json(const instrument::MeasuredCurve& curve) {
  try {
    const instrument::LorcaParameters p = instrument::fit_lorca_parameters(curve);
    return {{"excluded_lines", p.excluded_lines},
            {"linear", lb_json(p.linear)},
            {"nonlinear", lb_json(p.nonlinear)}};
  } catch (const InputError& e) {
    return {{"error", e.what()}};
  }
}

/// The G_s fit of the points in the window, with everything `vekta fit --json` lists for it.
void add_shear_modulus_fit(nlohmann::json& j, const FitOptions& opt,
                           const instrument::MeasuredCurve& all, const std::string& model_path,
                           instrument::ModelInterpolant interpolant) {
  const instrument::MeasuredCurve data =
      fitting_window(all, opt.stress_min_Pa, opt.stress_max_Pa, opt.csv_path);
  nlohmann::json excluded =
      nlohmann::json::array();  // points outside the window stay in the output
  for (const auto& p : all.points)
    if (!in_window(p, opt.stress_min_Pa, opt.stress_max_Pa))
      excluded.push_back({{"line", p.line}, {"shear_stress_Pa", p.shear_stress_Pa}, {"EI", p.EI}});
  const ModelFromFile model = read_model_curve(model_path, interpolant);
  const instrument::FitResult f = instrument::fit_shear_modulus(data, model.curve, model.length_um);
  std::vector<double> stresses;
  for (const auto& p : data.points) stresses.push_back(p.shear_stress_Pa);
  const auto fitted = instrument::fitted_curve(f, model.curve, model.length_um, stresses);
  j["model"] = model.file;
  j["interpolant"] =
      std::string(names::name_of(instrument::kModelInterpolantNames, model.curve.interpolant()));
  j["G_s_uN_per_m"] = f.G_s_uN_per_m;
  j["ci95_uN_per_m"] = {f.ci_low_uN_per_m, f.ci_high_uN_per_m};
  j["ci_at_range_end"] = {f.ci_low_at_range_end, f.ci_high_at_range_end};
  j["admissible_range_uN_per_m"] = {f.range_low_uN_per_m, f.range_high_uN_per_m};
  j["weighted"] = f.weighted;
  j["reduced_chi2"] = finite_or_null(f.reduced_chi2);
  j["residuals"] = residuals_json(f);
  j["stress_window_Pa"] = {opt.stress_min_Pa, opt.stress_max_Pa};
  j["excluded"] = excluded;
  nlohmann::json curve = nlohmann::json::array();
  for (size_t k = 0; k < stresses.size(); ++k)
    curve.push_back({{"shear_stress_Pa", stresses[k]},
                     {"EI", fitted[k] ? nlohmann::json(*fitted[k]) : nlohmann::json(nullptr)}});
  j["fitted_curve"] = curve;
  if (!opt.per_point) return;
  nlohmann::json pp = nlohmann::json::array();
  for (const auto& p : instrument::invert_per_point(all, model.curve, model.length_um))
    pp.push_back(
        {{"line", p.line},
         {"shear_stress_Pa", p.shear_stress_Pa},
         {"EI", p.EI},
         {"inside", p.inside},
         {"G_s_uN_per_m", p.inside ? nlohmann::json(p.G_s_uN_per_m) : nlohmann::json(nullptr)},
         {"ci95_uN_per_m",
          p.inside ? nlohmann::json{finite_or_null(p.low_uN_per_m), finite_or_null(p.high_uN_per_m)}
                   : nlohmann::json(nullptr)}});
  j["per_point"] = pp;
}

std::string interval_text(const nlohmann::json& f, const char* label, const char* value,
                          const char* ci, const char* unit) {
  const auto num = [](const nlohmann::json& v) {
    if (v.is_null()) return std::string("unbounded");
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v.get<double>());
    return std::string(b);
  };
  return std::string(label) + " = " + num(f[value]) + unit + " [" + num(f[ci][0]) + ", " +
         num(f[ci][1]) + "]";
}

void print_lorca(const std::string& what, const nlohmann::json& p) {
  if (p.contains("error")) {
    std::cout << what << ": " << p["error"].get<std::string>() << "\n";
    return;
  }
  std::cout << what << " (Lineweaver-Burk, 95 % intervals):\n";
  for (const char* form : {"linear", "nonlinear"}) {
    const nlohmann::json& f = p[form];
    std::cout << "  "
              << (std::string(form) == "linear" ? "linear (1/EI on 1/stress)"
                                                : "non-linear least squares")
              << ": " << interval_text(f, "EI_max", "EI_max", "EI_max_ci95", "") << ", "
              << interval_text(f, "SS½", "SS_half_Pa", "SS_half_ci95_Pa", " Pa") << ", "
              << interval_text(f, "SS½/EI_max", "SS_half_over_EI_max_Pa",
                               "SS_half_over_EI_max_ci95_Pa", " Pa");
    if (!f["reduced_chi2"].is_null())
      std::cout << " (weighted; reduced chi2 " << f["reduced_chi2"].get<double>() << ")";
    std::cout << "\n";
  }
}

}  // namespace

nlohmann::json model_lorca_parameters(const std::string& curve_path) {
  nlohmann::json out = nlohmann::json::array();
  for (const SimulatedCurves& c : read_simulated_curves(curve_path))
    out.push_back({{"geometry", c.geometry},
                   {"G_s_uN_per_m", c.G_s_uN_per_m},
                   {"D_xy_mean", lorca_json(c.D_xy_mean)},
                   {"EI_diffraction", lorca_json(c.EI_diffraction)}});
  return out;
}

nlohmann::json fit_summary(const FitOptions& opt) {
  if (opt.geometry != "normal" && opt.geometry != "swollen")
    throw InputError("command line", "--geometry", opt.geometry, "expected normal or swollen");
  const instrument::ModelInterpolant interpolant = names::value_of(
      instrument::kModelInterpolantNames, opt.interpolant, "command line", "--interpolant");
  const instrument::MeasuredCurve all = instrument::read_curve_csv(opt.csv_path);
  nlohmann::json j{{"status", "complete"}, {"data", opt.csv_path}};
  // Without --model: the shipped master curve of --geometry and --viscosity-ratio.
  const bool master = opt.model_path.empty();
  const std::string model =
      master ? master_curve_path(opt.geometry, opt.viscosity_ratio, "--viscosity-ratio")
             : model_file(opt);
  add_shear_modulus_fit(j, opt, all, model, interpolant);
  j["model_kind"] = master ? "master curve" : "curve file";
  // The instrument's parameters are of the whole scan: every point, whatever --stress-range.
  j["lorca_parameters"] = {{"confidence", 0.95}, {"data", lorca_json(all)}};
  // A master curve's stresses and G_s only label its capillary numbers: no simulated LORCA curve.
  if (!master) j["lorca_parameters"]["model"] = model_lorca_parameters(model);
  return j;
}

int run_fit_command(const FitOptions& opt) {
  const nlohmann::json j = fit_summary(opt);
  if (opt.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  if (j.contains("G_s_uN_per_m")) {
    const auto ci = j["ci95_uN_per_m"];
    std::cout << "G_s = " << j["G_s_uN_per_m"].get<double>() << " µN/m, 95 % interval ["
              << ci[0].get<double>() << ", " << ci[1].get<double>() << "] (reduced chi2 "
              << j["reduced_chi2"] << ", " << j["residuals"].size() << " of "
              << j["residuals"].size() + j["excluded"].size() << " points); model "
              << j["model"].get<std::string>() << "\n";
    if (j["model_kind"] == "master curve" && !opt.quiet)
      std::cerr << "vekta fit: model: the shipped master curve of the " << opt.geometry
                << " cell at lambda = " << opt.viscosity_ratio << " ("
                << j["model"].get<std::string>()
                << ", data/SOURCES.md); --model takes a protocol or a curve file instead\n";
    const auto at_end = j["ci_at_range_end"], range = j["admissible_range_uN_per_m"];
    if (at_end[0].get<bool>() || at_end[1].get<bool>())
      std::cerr << "vekta fit: note: the interval reaches the end of the admissible range ["
                << range[0].get<double>() << ", " << range[1].get<double>()
                << "] µN/m, beyond which a point leaves the model's Ca span: "
                << "it is bounded by the model curve, not by the data (extend the sweep or narrow "
                   "--stress-range)\n";
  }
  if (!opt.lb) return kExitOk;
  const nlohmann::json& lp = j["lorca_parameters"];
  print_lorca("EI_max and SS½ of " + opt.csv_path, lp["data"]);
  if (lp.contains("model"))
    for (const auto& m : lp["model"]) {
      char head[160];
      std::snprintf(head, sizeof head, "model %s, %s cell, G_s = %.4g µN/m",
                    j["model"].get<std::string>().c_str(), m["geometry"].get<std::string>().c_str(),
                    m["G_s_uN_per_m"].get<double>());
      print_lorca(std::string(head) + ", D_xy_mean", m["D_xy_mean"]);
      print_lorca(std::string(head) + ", EI_diffraction", m["EI_diffraction"]);
    }
  return kExitOk;
}

}  // namespace vekta::cli
