#include "cli/report.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/oscillation.hpp"
#include "cli/case_images.hpp"
#include "cli/curve_file.hpp"
#include "cli/fit.hpp"
#include "cli/gnuplot.hpp"
#include "cli/html.hpp"
#include "cli/plot.hpp"
#include "core/errors.hpp"
#include "instrument/protocol_run.hpp"
#include "instrument/units_conversion.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {
namespace fs = std::filesystem;
using html::element;
using html::escape;
using html::number;
using Json = nlohmann::json;
namespace {

/// Everything the report shows, read once.
struct ReportInputs {
  CurveFile curve;
  Json resolved;              // /scene/resolved of the first case file on disk: the model as run
  std::string resolved_from;  // that case file
  Json fit;  // vekta fit's summary (with --data), else the model's LB parameters only
  /// The smallest and largest hinge penalty k of the case files on disk: drawn cases carry one
  /// that follows Ca (instrument::case_hinge_penalty).
  double hinge_min = 0.0, hinge_max = 0.0;
};

/// [numerics] hinge_penalty of a resolved scene (in [solver] in files written before [numerics]).
double hinge_penalty(const Json& r) {
  return (r.contains("numerics") ? r["numerics"] : r["solver"])["hinge_penalty"].get<double>();
}

ReportInputs read_inputs(const ReportOptions& opt) {
  ReportInputs in{read_curve_file(opt.curve_path), Json::object(), "", Json::object(), 0.0, 0.0};
  for (const CurveCase& c : in.curve.cases) {
    if (!fs::exists(c.run_file)) continue;
    const io::H5File h5(c.run_file, io::H5File::Mode::read_only);
    const Json resolved = Json::parse(h5.read_string("/scene/resolved"));
    const double k = hinge_penalty(resolved);
    if (in.resolved_from.empty()) {
      in.resolved = resolved;
      in.resolved_from = c.run_file;
      in.hinge_min = in.hinge_max = k;
    }
    in.hinge_min = std::min(in.hinge_min, k);
    in.hinge_max = std::max(in.hinge_max, k);
  }
  if (in.resolved_from.empty())
    throw InputError(opt.curve_path, "cases", opt.curve_path + ".cases/",
                     "no case file of the curve is on disk");
  if (opt.data_path.empty()) {
    in.fit["lorca_parameters"] = {{"confidence", 0.95},
                                  {"model", model_lorca_parameters(opt.curve_path)}};
    return in;
  }
  FitOptions fo;
  fo.csv_path = opt.data_path;
  fo.model_path = opt.curve_path;
  fo.stress_min_Pa = opt.stress_min_Pa;
  fo.stress_max_Pa = opt.stress_max_Pa;
  fo.per_point = true;
  fo.quiet = true;
  in.fit = fit_summary(fo);
  return in;
}

std::string list_text(const std::vector<double>& v, const char* unit) {
  std::string s;
  for (const double x : v) s += (s.empty() ? "" : ", ") + number(x);
  return s + unit;
}

std::string protocol_section(const CurveFile& curve) {
  const instrument::ProtocolConfig& p = curve.protocol;
  std::string geometries;
  for (const auto g : p.cell.geometries)
    geometries += (geometries.empty() ? "" : ", ") + instrument::to_string(g);
  const std::vector<std::vector<std::string>> rows{
      {"name", escape(p.name)},
      {"instrument", instrument::to_string(p.instrument)},
      {"wall shear stresses", list_text(p.sweep.shear_stress_Pa, " Pa")},
      {"medium viscosity", number(p.medium.viscosity_mPa_s) + " mPa·s"},
      {"G_s", list_text(p.cell.G_s_uN_per_m, " µN/m")},
      {"cell geometry", geometries},
      {"viscosity ratio λ", number(p.cell.viscosity_ratio)},
      {"D_xy tolerance",
       number(p.accuracy.D_xy_abs_tol) + " (absolute, of the time-averaged D_xy)"},
      {"curve file", escape(curve.path)}};
  return element("h2", "1. Protocol") + "\n" + html::table({}, rows, "keys") +
         element("pre", escape(p.text), "class=\"protocol\"") + "\n";
}

/// k of the cases with its unit: one number, or its range over the cases and how drawn cases
/// set it.
std::string hinge_text(const ReportInputs& in) {
  if (in.hinge_min == in.hinge_max) return number(in.hinge_min) + " G_s l";
  return number(in.hinge_min) + "–" + number(in.hinge_max) +
         " G_s l (by case; drawn cases carry k = max(" + number(instrument::kImageHingePenaltyMin) +
         ", " + number(instrument::kImageHingePenaltyPerCa) + " Ca))";
}

/// [numerics] hinge_reference of a resolved scene: "rest" or "flat" ("flat" in files written
/// before the key existed).
std::string hinge_reference(const Json& r) {
  return (r.contains("numerics") ? r["numerics"] : r["solver"]).value("hinge_reference", "flat");
}

/// [prestress] form of a resolved scene: "stretch" or "tension" ("stretch" in files written
/// before the key).
std::string prestress_form(const Json& r) {
  return r["prestress"].value("form", "stretch");
}

/// "C = 1" (Skalak) or "psi = 0.3" (Mooney-Rivlin) from a resolved scene.
std::string law_parameter_text(const Json& r) {
  const char* key = r["cell"].contains("psi") ? "psi" : "C";
  return std::string(key) + " = " + number(r["cell"][key].get<double>());
}

std::string assumptions(const ReportInputs& in) {
  const Json& r = in.resolved;
  const instrument::ProtocolConfig& p = in.curve.protocol;
  const double l_um = instrument::length_unit_um(p.cell.geometries.front(), p.model.length_unit);
  const std::string unit = units::to_string(p.model.length_unit);
  return element(
      "p",
      "The model is one erythrocyte in unbounded simple shear at zero Reynolds number (Stokes "
      "flow): no walls, "
      "no neighbouring cells. Its membrane is hyperelastic, the " +
          escape(r["cell"]["law"].get<std::string>()) + " law with " + law_parameter_text(r) +
          ", with <b>no membrane viscosity</b> and "
          "<b>no bending stiffness</b>: it resists only in-plane shear and area change. (The "
          "penalty k = " +
          hinge_text(in) +
          " on normal jumps across element edges keeps "
          "the discretised membrane from folding along them; it vanishes on " +
          (hinge_reference(r) == "rest"
               ? std::string("the rest shape (it is measured from the rest shape's own jumps)")
               : std::string("a smooth surface")) +
          " and is not a bending modulus.) Cytoplasm and medium are Newtonian with <b>viscosity "
          "ratio λ = " +
          number(r["flow"]["viscosity_ratio"].get<double>()) + "</b>; the medium's " +
          number(p.medium.viscosity_mPa_s) +
          " mPa·s sets only the time scale (shear rate = stress / viscosity). The rest shape is "
          "the Evans–Fung cell, "
          "tilted " +
          number(r["cell"]["tilt_deg"].get<double>()) +
          "° at the start; its area is held by the "
          "prestress (mode " +
          escape(r["prestress"]["mode"].get<std::string>()) + ", form " +
          escape(prestress_form(r)) +
          "). Stress enters only as the "
          "<b>capillary number Ca = l σ / G_s with l = " +
          unit + " = " + number(l_um) +
          " µm</b> (the a_eq "
          "convention reproduces the dissertation's Fig. 6.8 regression; with R0 the same σ and "
          "G_s give a larger "
          "Ca). D_xy is the deformation of the xy projection of the equivalent ellipsoid, averaged "
          "over the periodic "
          "steady state; the diffraction EI is read from the summed Fraunhofer patterns of the "
          "silhouettes of the "
          "last period, as a laser-diffraction ektacytometer reads its pattern, from a single cell "
          "rather than a "
          "population.");
}

std::string model_section(const ReportInputs& in) {
  const Json& r = in.resolved;
  const std::vector<std::vector<std::string>> rows{
      {"membrane law", escape(r["cell"]["law"].get<std::string>()) + ", " + law_parameter_text(r)},
      {"length unit l of Ca", escape(r["cell"]["length_unit"].get<std::string>())},
      {"prestress", escape(r["prestress"]["mode"].get<std::string>()) + ", area control " +
                        escape(r["prestress"]["controller"].get<std::string>()) + ", form " +
                        escape(prestress_form(r))},
      {"edge penalty k", hinge_text(in) + ", from the " + escape(hinge_reference(r)) + " edge"},
      {"time stepping", escape(r["time"]["scheme"].get<std::string>()) + ", tolerance " +
                            number(r["time"]["tolerance"].get<double>())},
      {"steady state",
       (names::find(analysis::kSteadyTestNames, r["time"]["steady_test"].get<std::string>()) ==
                analysis::SteadyTest::section
            ? "the shape (L, W, S, D_xy, Φ) at successive maxima of L repeats within "
            : "two successive period means of D_xy within ") +
           number(r["time"]["steady_tolerance"].get<double>()) + ", t ≤ " +
           number(r["time"]["t_end"].get<double>()) + "/G"},
      {"GMRES", "relative residual " + number(r["solver"]["gmres_tolerance"].get<double>())},
      {"frames", "every " + number(r["output"]["frame_interval"].get<double>()) + "/G"}};
  return element("h2", "2. Model") + "\n" + assumptions(in) + "\n" +
         html::table({"setting", "value"}, rows, "keys") +
         element("p", "Settings as stored in " + escape(in.resolved_from) + ":/scene/resolved.",
                 "class=\"note\"") +
         "\n";
}

/// (N_E, N_B) of a case from its file; "missing" when it is not on disk.
std::string mesh_text(const CurveCase& c) {
  if (!fs::exists(c.run_file)) return "missing";
  const io::H5File h5(c.run_file, io::H5File::Mode::read_only);
  return "(" + number(h5.read_doubles("/mesh/n_elements")[0]) + ", " +
         number(h5.read_doubles("/mesh/n_b")[0]) + ")";
}

std::string cases_section(const CurveFile& curve) {
  std::vector<std::vector<std::string>> rows;
  double total = 0.0;
  for (const CurveCase& c : curve.cases) {
    total += c.row.wall_seconds;
    rows.push_back({std::to_string(c.c.index), number(c.c.shear_stress_Pa),
                    number(c.c.G_s_uN_per_m), instrument::to_string(c.c.geometry),
                    number(c.c.capillary_number), mesh_text(c), number(c.row.D_xy_mean),
                    html::interval(c.row.D_xy_p05, c.row.D_xy_p95), number(c.row.EI_diffraction),
                    c.converged() ? "yes" : "<b>no</b>",
                    c.row.wall_seconds > 0.0 ? number(c.row.wall_seconds) : "reused"});
  }
  return element("h2", "3. Cases: mesh and wall time") + "\n" +
         html::table({"case", "σ (Pa)", "G_s (µN/m)", "geometry", "Ca", "mesh (N_E, N_B)",
                      "D_xy mean", "D_xy 5–95 %", "EI diffraction", "converged", "wall time (s)"},
                     rows) +
         element("p",
                 "Total wall time of the cases run for this curve file: " + number(total) +
                     " s (a case reused from an earlier run of the protocol shows no time).",
                 "class=\"note\"") +
         "\n";
}

std::string curve_section(const ReportOptions& opt, const CurveFile& curve,
                          const fs::path& scratch) {
  bool any = false;
  for (const CurveCase& c : curve.cases) any = any || c.converged();
  std::string out = element("h2", "4. Elongation-index curve") + "\n";
  if (!any) return out + element("p", "No case converged: there is no curve to draw.") + "\n";
  PlotOptions po;
  po.curve_paths = {opt.curve_path};
  po.data_path = opt.data_path;
  po.output_path = (scratch / "curve.png").string();
  po.stress_min_Pa = opt.stress_min_Pa;
  po.stress_max_Pa = opt.stress_max_Pa;
  plot_ei_curve(po);
  out +=
      element("figure",
              html::png_image(po.output_path, "EI against shear stress", 900) +
                  element("figcaption",
                          "The simulated curve (converged cases) against wall shear "
                          "stress; with data: the measured points (±SD), the model at the fitted "
                          "G_s and the Lineweaver–Burk fit of the data.")) +
      "\n";
  if (curve.protocol.instrument != instrument::InstrumentKind::rheoscope) return out;
  const io::H5File h5(opt.curve_path, io::H5File::Mode::read_only);
  if (!h5.exists("/rheoscope/shear_stress_Pa") ||
      h5.read_doubles("/rheoscope/shear_stress_Pa").empty())
    return out +
           element("p",
                   "No stress has all its cases finished: there is no rheoscope distribution.") +
           "\n";
  PlotOptions rheo;
  rheo.curve_paths = {opt.curve_path};
  rheo.output_path = (scratch / "rheoscope.png").string();
  plot_rheoscope_distributions(rheo);
  return out +
         element("figure",
                 html::png_image(rheo.output_path, "rheoscope D_xy distribution", 900) +
                     element("figcaption",
                             "The rheoscope's view: the D_xy of each sampled cell, seen "
                             "once at a random phase of its oscillation, as a probability density "
                             "per stress (bins of 0.01).")) +
         "\n";
}

std::string fit_tables(const Json& f) {
  const Json ci = f["ci95_uN_per_m"], range = f["admissible_range_uN_per_m"];
  const std::vector<std::vector<std::string>> summary{
      {"G_s", number(f["G_s_uN_per_m"].get<double>()) + " µN/m"},
      {"95 % interval", html::interval(ci[0].get<double>(), ci[1].get<double>()) + " µN/m"},
      {"reduced χ²",
       f["reduced_chi2"].is_null() ? "n/a (no SDs)" : number(f["reduced_chi2"].get<double>())},
      {"weighted by 1/SD²", f["weighted"].get<bool>() ? "yes" : "no"},
      {"points fitted", std::to_string(f["residuals"].size()) + " (stress window " +
                            html::interval(f["stress_window_Pa"][0].get<double>(),
                                           f["stress_window_Pa"][1].get<double>()) +
                            " Pa; " + std::to_string(f["excluded"].size()) + " outside)"},
      {"admissible G_s", html::interval(range[0].get<double>(), range[1].get<double>()) + " µN/m"}};
  std::vector<std::vector<std::string>> res, pp;
  for (const Json& r : f["residuals"])
    res.push_back({std::to_string(r["line"].get<int>()), number(r["shear_stress_Pa"].get<double>()),
                   number(r["EI"].get<double>()), number(r["capillary_number"].get<double>()),
                   number(r["model"].get<double>()), number(r["residual"].get<double>()),
                   number(r["normalised"].get<double>())});
  for (const Json& p : f["per_point"]) {
    const bool in = p["inside"].get<bool>();
    const auto end = [](const Json& v) {
      return v.is_null() ? std::string("n/a") : number(v.get<double>());
    };
    pp.push_back(
        {number(p["shear_stress_Pa"].get<double>()), number(p["EI"].get<double>()),
         in ? number(p["G_s_uN_per_m"].get<double>()) : "outside the model's D_xy range",
         in ? "[" + end(p["ci95_uN_per_m"][0]) + ", " + end(p["ci95_uN_per_m"][1]) + "]" : ""});
  }
  return html::table({}, summary, "keys") + element("h3", "Residuals of the fitted points") + "\n" +
         html::table(
             {"CSV line", "σ (Pa)", "EI measured", "Ca", "model D_xy", "residual", "normalised"},
             res) +
         element("h3", "G_s of each point inverted alone") + "\n" +
         html::table({"σ (Pa)", "EI", "G_s (µN/m)", "95 % interval (µN/m)"}, pp);
}

std::string fit_section(const ReportOptions& opt, const Json& fit) {
  std::string out = element("h2", "5. Fit of G_s") + "\n";
  if (!fit.contains("G_s_uN_per_m"))
    return out + element("p", "No measured curve was given (--data CSV): no fit.") + "\n";
  return out +
         element("p",
                 "Least squares in log G_s of the measured EI (" + escape(opt.data_path) +
                     ") against the model's monotone D_xy(Ca), 95 % profile-likelihood interval "
                     "(vekta fit).") +
         "\n" + fit_tables(fit);
}

/// One row of the EI_max/SS½ table; `scale` maps the model's SS½ to the fitted G_s (0: none).
std::vector<std::string> lb_row(const std::string& curve, const std::string& form, const Json& f,
                                double scale) {
  const auto v = [&](const char* k) { return f[k].is_null() ? std::nan("") : f[k].get<double>(); };
  const auto ci = [&](const char* k) {
    const auto end = [&](int i, double inf) {
      return f[k][i].is_null() ? inf : f[k][i].get<double>();
    };
    return html::interval(end(0, -INFINITY), end(1, INFINITY));
  };
  const std::string fit_quality = form == "linear" ? "R² " + number(v("r_squared"))
                                  : f["reduced_chi2"].is_null()
                                      ? "unweighted"
                                      : "χ²/dof " + number(v("reduced_chi2"));
  return {curve,
          form,
          number(v("EI_max")) + " " + ci("EI_max_ci95"),
          number(v("SS_half_Pa")) + " " + ci("SS_half_ci95_Pa"),
          number(v("SS_half_over_EI_max_Pa")) + " " + ci("SS_half_over_EI_max_ci95_Pa"),
          scale > 0.0 ? number(scale * v("SS_half_Pa")) : "",
          std::to_string(f["points"].get<int>()),
          number(v("residual_sd")),
          fit_quality};
}

void lb_rows(std::vector<std::vector<std::string>>& rows, const std::string& curve, const Json& p,
             double scale) {
  if (p.contains("error")) {
    rows.push_back({curve, escape(p["error"].get<std::string>()), "", "", "", "", "", "", ""});
    return;
  }
  for (const char* form : {"linear", "nonlinear"})
    rows.push_back(lb_row(curve, form, p[form], scale));
}

std::string lorca_section(const ReportOptions& opt, const Json& fit) {
  const Json& lp = fit["lorca_parameters"];
  std::vector<std::vector<std::string>> rows;
  if (lp.contains("data"))
    lb_rows(rows, "data: " + escape(fs::path(opt.data_path).filename().string()), lp["data"], 0.0);
  const double g_fit = fit.contains("G_s_uN_per_m") ? fit["G_s_uN_per_m"].get<double>() : 0.0;
  for (const Json& m : lp["model"]) {
    const std::string who = "model, " + m["geometry"].get<std::string>() + ", G_s " +
                            number(m["G_s_uN_per_m"].get<double>());
    const double scale = g_fit > 0.0 ? g_fit / m["G_s_uN_per_m"].get<double>() : 0.0;
    lb_rows(rows, who + ": D_xy mean", m["D_xy_mean"], scale);
    lb_rows(rows, who + ": EI diffraction", m["EI_diffraction"], scale);
  }
  return element("h2", "6. EI_max and SS½") + "\n" +
         element("p",
                 "Lineweaver–Burk form EI = EI_max σ / (SS½ + σ), fitted linearly (1/EI against "
                 "1/σ, unweighted, "
                 "as the LORCA software) and by non-linear least squares (weights 1/SD² when the "
                 "data have SDs; "
                 "intervals scaled by the residuals) [Baskurt et al. 2009]. Data: every measured "
                 "point; model: its "
                 "simulated curves at the protocol's stresses. Because D_xy depends on σ only "
                 "through Ca = l σ/G_s, "
                 "the model's SS½ at the fitted G_s is its SS½ × G_s,fit/G_s (column “SS½ at "
                 "fitted G_s”).") +
         "\n" +
         html::table({"curve", "form", "EI_max [95 %]", "SS½ (Pa) [95 %]", "SS½/EI_max (Pa) [95 %]",
                      "SS½ at fitted G_s (Pa)", "points", "residual SD", "fit"},
                     rows);
}

std::string cells_section(const CurveFile& curve, const fs::path& scratch, int px) {
  std::string out =
      element("h2", "7. The cell at each stress") + "\n" +
      element("p",
              "At the time of maximum D_xy in each case's averaging window: left, the instrument's "
              "view along z, the velocity-gradient direction in which the laser crosses the gap "
              "(bright field, scale bar in µm); right, 3-D, "
              "coloured by the largest principal tension (units of G_s).") +
      "\n";
  for (const CurveCase& c : curve.cases) {
    if (!fs::exists(c.run_file)) continue;
    double t_start = 0.0;
    {
      const io::H5File h5(c.run_file, io::H5File::Mode::read_only);
      if (h5.exists("/steady/t_start")) t_start = h5.read_doubles("/steady/t_start")[0];
    }
    const std::string stem = (scratch / ("case_" + std::to_string(c.c.index))).string();
    const CaseImages im = render_case_images(c.run_file, t_start, stem,
                                             std::to_string(px) + "x" + std::to_string(px));
    const std::string caption =
        "σ = " + number(c.c.shear_stress_Pa) + " Pa, G_s = " + number(c.c.G_s_uN_per_m) +
        " µN/m, Ca = " + number(c.c.capillary_number) + ", t = " + number(im.t) + "/G; D_xy mean " +
        number(c.row.D_xy_mean) + (c.converged() ? "" : " (not converged)");
    out += element("figure",
                   element("div",
                           html::png_image(im.xy_png, "xy view, " + caption, px) +
                               html::png_image(im.three_d_png, "3-D view, " + caption, px),
                           "class=\"pair\"") +
                       element("figcaption", escape(caption)),
                   "class=\"cell\"") +
           "\n";
  }
  return out;
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',sans-serif;max-width:1100px;margin:2em auto;padding:0 "
    "1em;color:#222;"
    "line-height:1.45}h1{font-size:1.6em}h2{border-bottom:1px solid "
    "#ccc;padding-bottom:.2em;margin-top:1.8em}"
    "table{border-collapse:collapse;margin:.6em 0;font-size:.92em}th,td{border:1px solid "
    "#ccc;padding:.25em .6em;"
    "text-align:left;vertical-align:top}th{background:#f0f0f0}table.keys "
    "td:first-child{font-weight:bold}"
    "pre.protocol{background:#f7f7f7;border:1px solid "
    "#ddd;padding:.6em;font-size:.85em;overflow-x:auto}"
    "p.note,p.meta{color:#555;font-size:.9em}figure{margin:1em "
    "0}figcaption{font-size:.9em;color:#444}"
    "div.pair{display:flex;gap:8px;flex-wrap:wrap}";

std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
         "<meta charset=\"utf-8\"/>\n" +
         element("title", escape(title)) + "\n" + element("style", kStyle) + "\n</head>\n<body>\n" +
         element("h1", escape(title)) + "\n" + body + "</body>\n</html>\n";
}

}  // namespace

int run_report_command(const ReportOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.output_path.empty())
    throw InputError("command line", "-o", "", "the report's HTML file is required");
  const ReportInputs in = read_inputs(opt);
  const fs::path scratch = plot_scratch_directory("report");
  std::string body;
  try {
    body = protocol_section(in.curve) + model_section(in) + cases_section(in.curve) +
           curve_section(opt, in.curve, scratch) + fit_section(opt, in.fit) +
           lorca_section(opt, in.fit) + cells_section(in.curve, scratch, opt.image_px);
  } catch (...) {
    fs::remove_all(scratch);
    throw;
  }
  fs::remove_all(scratch);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string meta =
      element("p",
              "Curve file " + escape(opt.curve_path) +
                  (opt.data_path.empty() ? "" : "; measured curve " + escape(opt.data_path)) +
                  ". Written by vekta report in " + number(seconds) + " s.",
              "class=\"meta\"");
  std::ofstream f(opt.output_path);
  f << page("vekta report: " + in.curve.protocol.name, meta + "\n" + body);
  if (!f) throw InputError(opt.output_path, "-o", "", "cannot write the report");
  if (!opt.quiet) std::cout << opt.output_path << "\n";
  return kExitOk;
}

}  // namespace vekta::cli
