#include "cli/bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cli/export.hpp"
#include "cli/gnuplot.hpp"
#include "config/scene_config.hpp"
#include "core/errors.hpp"
#include "dynamics/simulation.hpp"
#include "geometry/topology.hpp"
#include "io/toml_reader.hpp"
#include "stokes/options.hpp"

namespace vekta::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One resolution and time-stepping choice, applied on top of the bench's scene.
struct Setting {
  std::string label;
  int elements = 10, points = 12;
  config::TimeScheme scheme = config::TimeScheme::rk4;
  double dt = 5e-4;         // RK4 step (adaptive: the first step)
  double tolerance = 1e-6;  // adaptive local error
  long measure_steps = 0;   // > 0: time this many RK4 steps only and extrapolate
  double extrapolate_to =
      0.0;  // > 0: extrapolate to this time instead of t_end (a steady scene's answer)
  int singular_radial = 0, singular_angular = 0;  // Duffy rule ([numerics]); 0: the scene's
  // Levers of the solver and of the time stepping; absent: the scene's.
  std::optional<config::SymmetryMode> symmetry;
  std::optional<bool> preconditioner;  // lu
  std::optional<stokes::ResponseSolve> response;
  std::optional<config::AreaControl> controller;
  std::optional<analysis::SteadyTest> steady_test;
  int fsal = -1;  // -1 the scene's, 0 off, 1 on
};

struct BenchConfig {
  std::string name;
  config::SceneConfig scene;
  Setting reference;
  std::vector<Setting> settings;
};

Setting read_setting(io::TableReader r, const std::string& fallback_label, bool allow_subset) {
  Setting s;
  s.elements = r.integer("elements", s.elements, geometry::Topology::kMinElements,
                         geometry::Topology::kMaxElements);
  if (!geometry::Topology::supported(s.elements))
    r.fail("elements", std::to_string(s.elements),
           "expected " + geometry::Topology::element_counts());
  s.points = r.integer("points", s.points, 4, stokes::kMaxPoints);
  s.scheme = r.choice("scheme", s.scheme, config::kTimeSchemeNames);
  s.dt = r.positive("dt", s.dt, 1.0);
  s.tolerance = r.positive("tolerance", s.tolerance, 1e-2);
  if (allow_subset) {
    s.measure_steps = r.integer("measure_steps", 0, 0, 100000000);
    s.extrapolate_to = r.number("extrapolate_to", 0.0, 0.0, 1e6);
    if (s.extrapolate_to > 0 && s.measure_steps == 0)
      r.fail("extrapolate_to", std::to_string(s.extrapolate_to), "needs measure_steps");
  }
  s.singular_radial = r.integer("singular_radial", 0, 0, 64);
  s.singular_angular = r.integer("singular_angular", 0, 0, 64);
  if ((s.singular_radial > 0) != (s.singular_angular > 0))
    r.fail(s.singular_radial > 0 ? "singular_angular" : "singular_radial", "(missing)",
           "give both singular_radial and singular_angular, or neither");
  if (s.measure_steps > 0 && s.scheme != config::TimeScheme::rk4)
    r.fail("measure_steps", std::to_string(s.measure_steps),
           "only a fixed-step (rk4) setting can be extrapolated");
  const auto lever = [&](const char* key, auto& out, const auto& table) {
    if (r.has(key)) out = r.choice(key, table.entries[0].first, table);
  };
  lever("symmetry", s.symmetry, config::kSymmetryNames);
  lever("preconditioner", s.preconditioner, config::kPreconditionerNames);
  lever("response", s.response, config::kResponseSolveNames);
  lever("controller", s.controller, config::kAreaControlNames);
  lever("steady_test", s.steady_test, analysis::kSteadyTestNames);
  if (r.has("fsal")) s.fsal = r.boolean("fsal", true) ? 1 : 0;
  std::ostringstream label;
  label << "(" << s.elements << "," << s.points << ") " << config::to_string(s.scheme) << " ";
  if (s.scheme == config::TimeScheme::rk4)
    label << "dt " << s.dt;
  else
    label << "tol " << s.tolerance;
  if (s.singular_radial > 0) label << " Duffy " << s.singular_radial << "x" << s.singular_angular;
  if (s.symmetry) label << " symmetry " << config::to_string(*s.symmetry);
  if (s.preconditioner)
    label << " preconditioner " << names::name_of(config::kPreconditionerNames, *s.preconditioner);
  if (s.response) label << " response " << names::name_of(config::kResponseSolveNames, *s.response);
  if (s.controller) label << " " << config::to_string(*s.controller);
  if (s.fsal >= 0) label << (s.fsal ? " fsal" : " no-fsal");
  if (s.steady_test) label << " " << analysis::to_string(*s.steady_test);
  s.label = r.string("label", fallback_label.empty() ? label.str() : fallback_label);
  r.finish();
  return s;
}

BenchConfig load_bench(const std::string& path) {
  std::string text;
  const toml::table root = io::parse_toml_file(path, &text);
  io::TableReader top(path, "", &root);
  BenchConfig b;
  io::TableReader bench(path, "bench", top.subtable("bench"));
  b.name = bench.string("name", fs::path(path).stem().string());
  const std::string scene = bench.string("scene", "");
  if (scene.empty()) bench.fail("scene", "(missing)", "the scene file to benchmark is required");
  const double t_end = bench.number("t_end", 0.0, 0.0, 1e6);  // 0: the scene's
  bench.finish();
  const fs::path scene_path = fs::path(path).parent_path() / scene;
  if (!fs::exists(scene_path)) bench.fail("scene", scene, "no such file: " + scene_path.string());
  b.scene = config::load_scene(scene_path.string());
  if (t_end > 0) b.scene.time.t_end = t_end;
  if (b.scene.time.t_end <= 0)
    bench.fail("scene", scene, "the scene must be dynamic ([time] t_end > 0)");
  b.reference = read_setting(io::TableReader(path, "reference", top.subtable("reference")),
                             "reference", false);
  const std::vector<const toml::table*> settings = top.tables("setting");
  if (settings.empty())
    top.fail("setting", "(missing)", "at least one [[setting]] block is required");
  for (size_t k = 0; k < settings.size(); ++k)
    b.settings.push_back(read_setting(
        io::TableReader(path, "setting[" + std::to_string(k) + "]", settings[k]), "", true));
  top.finish();
  return b;
}

/// The dissertation's setting (§3.4, §6.3): N_E = 10, N_B = 12, RK4 with Δt = 5e-4.
bool is_dissertation_setting(const Setting& s) {
  return s.elements == 10 && s.points == 12 && s.scheme == config::TimeScheme::rk4 &&
         std::abs(s.dt - 5e-4) < 1e-12;
}

struct Row {
  Setting setting;
  dynamics::RunStatus status = dynamics::RunStatus::complete;
  std::string failure;
  double t_reached = 0;
  long steps = 0, steps_full = 0, evaluations = 0;
  double wall = 0, wall_per_step = 0, wall_per_evaluation = 0;
  bool extrapolated = false;
  double D = kNaN, D_xy = kNaN, D_xy_mean = kNaN, D_xy_range = kNaN, period = kNaN, t_steady = kNaN;
  double err_D = kNaN, err_D_xy = kNaN, err_D_xy_mean = kNaN, err_D_xy_range = kNaN,
         err_period = kNaN;
  stokes::BieCounters solver;
  std::string symmetry;
};

Row run_setting(const BenchConfig& b, const Setting& s, const fs::path& dir, bool quiet) {
  config::SceneConfig scene = b.scene;
  scene.mesh.elements = s.elements;
  scene.mesh.points = s.points;
  scene.time.scheme = s.scheme;
  scene.time.dt = s.dt;
  scene.time.tolerance = s.tolerance;
  if (s.singular_radial > 0) {
    scene.numerics.singular_radial = s.singular_radial;
    scene.numerics.singular_angular = s.singular_angular;
  }
  if (s.symmetry) scene.solver.symmetry = *s.symmetry;
  if (s.preconditioner) scene.solver.precondition = *s.preconditioner;
  if (s.response) scene.solver.response = *s.response;
  if (s.controller) scene.prestress.controller = *s.controller;
  if (s.fsal >= 0) scene.time.fsal = s.fsal == 1;
  if (s.steady_test) scene.time.steady_test = *s.steady_test;
  Row row;
  row.setting = s;
  const double t_end = scene.time.t_end;
  if (s.measure_steps > 0) {
    const double horizon = s.extrapolate_to > 0 ? s.extrapolate_to : t_end;
    row.steps_full = std::lround(std::ceil(horizon / s.dt - 1e-9));
    if (s.measure_steps < row.steps_full) {
      scene.time.t_end = static_cast<double>(s.measure_steps) * s.dt;
      row.extrapolated = true;
    }
  }
  // The results file keeps the scene as run: the base text plus the bench's overrides.
  std::ostringstream note;
  note << scene.text << "\n# vekta bench " << b.name << ", setting \"" << s.label
       << "\": [mesh] elements = " << s.elements << ", points = " << s.points
       << "; [time] scheme = " << config::to_string(s.scheme) << ", dt = " << s.dt
       << ", tolerance = " << s.tolerance << ", t_end = " << scene.time.t_end
       << "; [numerics] singular_radial = " << scene.numerics.singular_radial
       << ", singular_angular = " << scene.numerics.singular_angular
       << "; [solver] symmetry = " << config::to_string(scene.solver.symmetry)
       << ", preconditioner = "
       << names::name_of(config::kPreconditionerNames, scene.solver.precondition)
       << ", response = " << names::name_of(config::kResponseSolveNames, scene.solver.response)
       << "; [prestress] controller = " << config::to_string(scene.prestress.controller)
       << "; [time] fsal = " << (scene.time.fsal ? "true" : "false") << "\n";
  scene.text = note.str();
  std::string file = s.label;
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  dynamics::Simulation sim(scene);
  dynamics::RunOptions ro;
  ro.output_path = (dir / (file + ".h5")).string();
  ro.quiet = quiet;
  if (!quiet) std::fprintf(stderr, "vekta bench: %s\n", s.label.c_str());
  const dynamics::RunOutcome out = sim.run(ro);
  write_xdmf_after_run(ro.output_path);
  row.status = out.status;
  row.failure = out.failure;
  row.t_reached = out.final.t;
  row.steps = out.steps;
  row.wall = out.wall_seconds;
  row.wall_per_step = out.steps > 0 ? out.wall_seconds / static_cast<double>(out.steps) : kNaN;
  row.evaluations = out.evaluations;
  row.wall_per_evaluation =
      out.evaluations > 0 ? out.wall_seconds / static_cast<double>(out.evaluations) : kNaN;
  row.solver = out.solver;
  row.symmetry = sim.symmetry().name();
  if (row.extrapolated) {
    row.wall = row.wall_per_step * static_cast<double>(row.steps_full);
    return row;  // no error: the run did not reach t_end
  }
  if (out.status != dynamics::RunStatus::complete) return row;
  row.D = out.final.D;
  row.D_xy = out.final.D_xy;
  if (out.steady.converged && out.steady.period > 0) {
    row.D_xy_mean = out.steady.D_xy_mean;
    row.D_xy_range = out.steady.D_xy_range;
    row.period = out.steady.period;
    row.t_steady = out.final.t;
  }
  return row;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void write_csv(const std::string& path, const BenchConfig& b, const Row& ref,
               const std::vector<Row>& rows) {
  std::ofstream f(path);
  if (!f) throw InputError(path, "-o", path, "cannot write the CSV file");
  f << "# vekta bench " << b.name << ": errors against the reference " << ref.setting.label
    << " (D(t_end) = " << csv_number(ref.D) << ", t_end = " << b.scene.time.t_end << ")\n"
    << "label,elements,points,nodes,scheme,dt,tolerance,symmetry,status,steps,evaluations,wall_s,"
       "wall_per_step_s,"
       "wall_per_evaluation_s,gmres_iterations,factorisations,extrapolated,D,err_D,D_xy,err_D_xy,D_"
       "xy_mean,"
       "err_D_xy_mean,D_xy_range,err_D_xy_range,period,err_period,t_steady,dissertation_setting,"
       "reference_cost_ratio\n";
  for (const Row& r : rows) {
    const Setting& s = r.setting;
    f << '"' << s.label << "\"," << s.elements << "," << s.points << ","
      << s.elements * s.points * s.points << "," << config::to_string(s.scheme) << ","
      << csv_number(s.dt) << "," << csv_number(s.tolerance) << ",\"" << r.symmetry << "\","
      << dynamics::to_string(r.status) << "," << (r.extrapolated ? r.steps_full : r.steps) << ","
      << r.evaluations << "," << csv_number(r.wall) << "," << csv_number(r.wall_per_step) << ","
      << csv_number(r.wall_per_evaluation) << "," << r.solver.iterations << ","
      << r.solver.factorisations << "," << (r.extrapolated ? 1 : 0) << "," << csv_number(r.D) << ","
      << csv_number(r.err_D) << "," << csv_number(r.D_xy) << "," << csv_number(r.err_D_xy) << ","
      << csv_number(r.D_xy_mean) << "," << csv_number(r.err_D_xy_mean) << ","
      << csv_number(r.D_xy_range) << "," << csv_number(r.err_D_xy_range) << ","
      << csv_number(r.period) << "," << csv_number(r.err_period) << "," << csv_number(r.t_steady)
      << "," << (is_dissertation_setting(s) ? 1 : 0) << ","
      << csv_number(ref.wall_per_evaluation / r.wall_per_evaluation) << "\n";
  }
}

/// Error of D against wall time, log-log, one labelled point per setting (gnuplot-nox). The data
/// and the script gnuplot is given are kept beside the picture (PNG's stem + .dat, .gp), so that
/// it can be checked and redrawn: block 0 the measured settings, block 1 the extrapolated ones.
/// Both axes autoscale over every point; names are written literally (no enhanced text).
void write_png(const std::string& png, const BenchConfig& b, const std::vector<Row>& rows) {
  const fs::path data = fs::absolute(fs::path(png).replace_extension(".dat"));
  const fs::path script = fs::absolute(fs::path(png).replace_extension(".gp"));
  const auto quoted = [](const std::string& label) {
    std::string q = "\"";
    for (const char c : label) q += c == '"' ? '\'' : c;
    return q + "\"";
  };
  {
    std::ofstream d(data);
    d << "# vekta bench " << b.name << ": wall_s |D - D_ref| setting\n# measured\n";
    for (const Row& r : rows) {
      if (r.extrapolated) continue;
      if (!(r.err_D > 0)) {
        d << "# not drawn (no error to plot on a log axis: the reference): " << r.setting.label
          << "\n";
        continue;
      }
      d << csv_number(r.wall) << " " << csv_number(r.err_D) << " " << quoted(r.setting.label)
        << "\n";
    }
    d << "\n\n# extrapolated wall time, drawn at the error of the same mesh when another setting "
         "measured it\n";
    for (const Row& r : rows) {
      if (!r.extrapolated) continue;
      double err = kNaN;
      for (const Row& o : rows)
        if (!o.extrapolated && o.setting.elements == r.setting.elements &&
            o.setting.points == r.setting.points && o.err_D > 0)
          err = o.err_D;
      d << csv_number(r.wall) << " " << csv_number(std::isnan(err) ? 1e-1 : err) << " "
        << quoted(r.setting.label + " (wall extrapolated)") << "\n";
    }
    if (!d) throw std::runtime_error("cannot write " + data.string());
  }
  const bool extrapolated =
      std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.extrapolated; });
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 1000,700 font 'DejaVu Sans,11'\n"
       << "set output '" << fs::absolute(png).string() << "'\n"
       << "set logscale xy\nset autoscale\nset offsets graph 0.05, graph 0.25, graph 0.1, graph "
          "0.1\n"
       << "set format y '10^{%L}'\nset grid\nset key off\n"
       << "set xlabel 'wall time (s)'\nset ylabel '|D - D_{ref}| at t_{end}'\n"
       << "set title 'vekta bench " << b.name << "' noenhanced\n"
       << "plot '" << data.string()
       << "' index 0 using 1:2 with points pt 7 ps 1.5 lc rgb '#08519c', \\\n"
       << "     '' index 0 using 1:2:3 with labels offset 1,0.6 left font ',9' noenhanced";
    if (extrapolated)
      gp << ", \\\n     '' index 1 using 1:2 with points pt 6 ps 2 lc rgb '#e6550d', \\\n"
         << "     '' index 1 using 1:2:3 with labels offset 1,-0.8 left font ',9' tc rgb '#e6550d' "
            "noenhanced";
    gp << "\n";
    if (!gp) throw std::runtime_error("cannot write " + script.string());
  }
  const fs::path dir = plot_scratch_directory("bench");
  fs::copy_file(script, dir / "plot.gp", fs::copy_options::overwrite_existing);
  run_gnuplot(dir);
}

}  // namespace

int run_bench_command(const BenchOptions& opt) {
  const BenchConfig b = load_bench(opt.bench_path);
  const fs::path dir = fs::path(opt.csv_path).replace_extension(".runs");
  fs::create_directories(dir);
  const Row ref = run_setting(b, b.reference, dir, opt.quiet);
  if (ref.status != dynamics::RunStatus::complete)
    throw NumericalError(
        ref.t_reached, "bench reference " + ref.setting.label,
        dynamics::to_string(ref.status) + (ref.failure.empty() ? "" : ": " + ref.failure),
        "choose a finer or more stable reference");
  std::vector<Row> rows;
  for (const Setting& s : b.settings) {
    Row r = run_setting(b, s, dir, opt.quiet);
    r.err_D = std::abs(r.D - ref.D);
    r.err_D_xy = std::abs(r.D_xy - ref.D_xy);
    r.err_D_xy_mean = std::abs(r.D_xy_mean - ref.D_xy_mean);
    r.err_D_xy_range = std::abs(r.D_xy_range - ref.D_xy_range);
    r.err_period = std::abs(r.period - ref.period);
    rows.push_back(r);
  }
  write_csv(opt.csv_path, b, ref, rows);
  if (!opt.png_path.empty()) write_png(opt.png_path, b, rows);

  const Row* diss = nullptr;
  for (const Row& r : rows)
    if (is_dissertation_setting(r.setting)) diss = &r;
  nlohmann::json j;
  j["bench"] = b.name;
  j["csv"] = opt.csv_path;
  auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  j["reference"] = {{"label", ref.setting.label},
                    {"D", ref.D},
                    {"D_xy", ref.D_xy},
                    {"D_xy_mean", num(ref.D_xy_mean)},
                    {"D_xy_range", num(ref.D_xy_range)},
                    {"wall_s", ref.wall},
                    {"steps", ref.steps}};
  for (const Row& r : rows)
    j["settings"].push_back(
        {{"label", r.setting.label},
         {"status", dynamics::to_string(r.status)},
         {"wall_s", num(r.wall)},
         {"extrapolated", r.extrapolated},
         {"steps", r.extrapolated ? r.steps_full : r.steps},
         {"evaluations", r.evaluations},
         {"wall_per_evaluation_s", num(r.wall_per_evaluation)},
         {"gmres_iterations", r.solver.iterations},
         {"factorisations", r.solver.factorisations},
         {"symmetry", r.symmetry},
         {"D", num(r.D)},
         {"err_D", num(r.err_D)},
         {"D_xy", num(r.D_xy)},
         {"err_D_xy", num(r.err_D_xy)},
         {"D_xy_mean", num(r.D_xy_mean)},
         {"err_D_xy_mean", num(r.err_D_xy_mean)},
         {"err_D_xy_range", num(r.err_D_xy_range)},
         {"t_steady", num(r.t_steady)},
         {"err_period", num(r.err_period)},
         {"wall_ratio_to_dissertation", diss ? num(r.wall / diss->wall) : nullptr},
         {"dissertation_setting", is_dissertation_setting(r.setting)},
         {"reference_cost_ratio", num(ref.wall_per_evaluation / r.wall_per_evaluation)}});
  if (opt.json) {
    std::cout << j.dump(2) << "\n";
  } else if (!opt.quiet) {
    std::printf("vekta bench %s: reference %s, D(t_end) = %.8f (%.1f s, %.3g ms/eval)\n",
                b.name.c_str(), ref.setting.label.c_str(), ref.D, ref.wall,
                1e3 * ref.wall_per_evaluation);
    // ratio: wall over the dissertation setting's (when the bench has one); ref/eval: the
    // reference's cost per velocity evaluation over the setting's. "-": not measured here.
    const auto cell = [](double v, bool scientific) {
      char buf[32] = "-";
      if (std::isfinite(v) && scientific) std::snprintf(buf, sizeof buf, "%.3e", v);
      if (std::isfinite(v) && !scientific) std::snprintf(buf, sizeof buf, "%.3g", v);
      return std::string(buf);
    };
    std::printf("  %-44s %10s %10s %12s %10s %12s %14s %s\n", "setting", "wall (s)", "ratio",
                "ms/eval", "ref/eval", "|D - D_ref|", "|Dxy_mean err|", "");
    for (const Row& r : rows)
      std::printf("  %-44s %10.1f %10s %12.3g %10.3g %12s %14s %s%s\n", r.setting.label.c_str(),
                  r.wall, cell(diss ? r.wall / diss->wall : kNaN, false).c_str(),
                  1e3 * r.wall_per_evaluation, ref.wall_per_evaluation / r.wall_per_evaluation,
                  cell(r.err_D, true).c_str(), cell(r.err_D_xy_mean, true).c_str(),
                  r.extrapolated ? "wall extrapolated " : "",
                  is_dissertation_setting(r.setting) ? "[dissertation]" : "");
    std::printf("  wrote %s\n", opt.csv_path.c_str());
  }
  return kExitOk;
}

}  // namespace vekta::cli
