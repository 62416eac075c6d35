// vekta: the virtual ektacytometer. One binary, one subcommand per task (README.md).
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <vector>

#include "cli/bench.hpp"
#include "cli/export.hpp"
#include "cli/fit.hpp"
#include "cli/plot.hpp"
#include "cli/protocol.hpp"
#include "cli/report.hpp"
#include "cli/simulate.hpp"
#include "core/build_info.hpp"
#include "core/errors.hpp"
#ifdef VEKTA_HAVE_RENDER
#include "render/render_command.hpp"
#endif

namespace {
/// `--stress-range LO HI` (Pa) of fit, plot and report: the fitting window, set when parsed.
void add_stress_range(CLI::App* cmd, double& lo_Pa, double& hi_Pa) {
  cmd->add_option_function<std::vector<double>>(
         "--stress-range",
         [&lo_Pa, &hi_Pa](const std::vector<double>& v) { lo_Pa = v[0], hi_Pa = v[1]; },
         "Fit only the points in [LO, HI] Pa")
      ->expected(2);
}

// SIGINT asks a running simulation to checkpoint and stop (exit 130); the only process state.
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) {
  g_interrupted.store(true);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace vekta;
  CLI::App app{"vekta: a virtual ektacytometer (Spectral Boundary Element method)"};
  app.set_version_flag("--version", build_info::describe(),
                       "Print the version and the git commit of this build, and exit");
  app.require_subcommand(1);

  cli::SimulateOptions sim;
  CLI::App* simulate = app.add_subcommand("simulate", "Run one cell in one flow (a scene file)");
  simulate->add_option("scene", sim.scene_path, "Scene file (TOML)");
  simulate->add_option("--resume", sim.resume_path, "Continue the run in this results file");
  simulate
      ->add_option(
          "--t-end", sim.t_end,
          "Run to this time (units of 1/G) whatever the scene's t_end and until; with --resume, "
          "continues a complete run too")
      ->check(CLI::PositiveNumber);
  sim.interrupted = &g_interrupted;
  std::signal(SIGINT, on_sigint);

  cli::ProtocolOptions prot;
  CLI::App* protocol =
      app.add_subcommand("protocol", "Run an instrument protocol (a sweep of cases)");
  protocol->add_option("protocol", prot.protocol_path, "Protocol file (TOML)")->required();
  protocol->add_option("-o,--output", prot.output_path,
                       "Curve file (HDF5); cases go to OUTPUT.cases/");
  protocol->add_flag("--json", prot.json, "Print a JSON summary on stdout");
  protocol->add_flag("--quiet", prot.quiet, "No progress on stderr");
  protocol->add_option("--threads", prot.threads,
                       "Threads for the cases, ramps in parallel (per rank under mpirun); "
                       "0: OMP_NUM_THREADS or all cores");
  protocol->add_option("--t-max", prot.t_max, "Upper bound on each case's time (units of 1/G)");
  protocol->add_flag("--no-ramp", prot.no_ramp,
                     "Start every stress from rest instead of the previous one");
  protocol->add_option("--seed", prot.seeds,
                       "Curve file whose converged cases may start a chain (nearest Ca, same "
                       "geometry, lambda, mesh)");
  prot.interrupted = &g_interrupted;

  cli::FitOptions fit;
  CLI::App* fit_cmd = app.add_subcommand("fit", "Fit G_s to a measured EI curve (CSV)");
  fit_cmd->add_option("curve", fit.csv_path, "Measured curve: shear_stress_Pa,EI[,EI_sd]")
      ->required();
  fit_cmd->add_option(
      "--model", fit.model_path,
      "Curve file (HDF5) or protocol (TOML); default: the shipped master curve (data/model/)");
  fit_cmd
      ->add_option("--geometry", fit.geometry,
                   "Without --model: the master curve's cell, normal or swollen")
      ->capture_default_str();
  fit_cmd
      ->add_option("--viscosity-ratio", fit.viscosity_ratio,
                   "Without --model: the master curve's lambda")
      ->capture_default_str();
  fit_cmd->add_flag("--lb", fit.lb,
                    "EI_max and SS½ (Lineweaver-Burk, linear and non-linear), 95 % intervals");
  fit_cmd
      ->add_option("--interpolant", fit.interpolant,
                   "The model curve in log Ca: spline (not-a-knot, monotone by Hyman's filter) "
                   "or pchip (Fritsch-Butland, the interpolant before 2026-12-24)")
      ->capture_default_str();
  fit_cmd->add_flag("--per-point", fit.per_point, "Also invert each point: G_s against stress");
  add_stress_range(fit_cmd, fit.stress_min_Pa, fit.stress_max_Pa);
  fit_cmd->add_flag("--json", fit.json, "Print a JSON summary on stdout");
  fit_cmd->add_flag("--quiet", fit.quiet, "No progress on stderr");

  cli::PlotOptions plot;
  CLI::App* plot_cmd =
      app.add_subcommand("plot", "Plot an EI curve, or rheoscope D_xy distributions (gnuplot)");
  plot_cmd
      ->add_option("curve", plot.curve_paths,
                   "Curve file written by vekta protocol; or rheoscope files, drawn side by side")
      ->required();
  plot_cmd->add_option("--data", plot.data_path, "Measured curve (CSV): points, error bars, fit");
  plot_cmd->add_option("-o,--output", plot.output_path, "Output PNG");
  add_stress_range(plot_cmd, plot.stress_min_Pa, plot.stress_max_Pa);
  simulate->add_option("-o,--output", sim.output_path, "Results file (HDF5)");
  simulate->add_flag("--json", sim.json, "Print a JSON summary on stdout");
  simulate->add_flag("--quiet", sim.quiet, "No progress on stderr");

  cli::BenchOptions bench;
  CLI::App* bench_cmd =
      app.add_subcommand("bench", "Speed against error: one scene at several resolutions");
  bench_cmd
      ->add_option("bench", bench.bench_path, "Bench file (TOML): scene, [reference], [[setting]]")
      ->required();
  bench_cmd->add_option("-o,--output", bench.csv_path,
                        "Table (CSV); runs go to OUTPUT stem + .runs/");
  bench_cmd->add_option("--png", bench.png_path, "Also plot error against wall time (PNG)");
  bench_cmd->add_flag("--json", bench.json, "Print a JSON summary on stdout");
  bench_cmd->add_flag("--quiet", bench.quiet, "No progress on stderr");

  cli::ReportOptions rep;
  CLI::App* report_cmd =
      app.add_subcommand("report", "One self-contained HTML report of a protocol run (and a fit)");
  report_cmd->add_option("curve", rep.curve_path, "Curve file written by vekta protocol")
      ->required();
  report_cmd->add_option("--data", rep.data_path,
                         "Measured curve (CSV): the G_s fit and its tables");
  add_stress_range(report_cmd, rep.stress_min_Pa, rep.stress_max_Pa);
  report_cmd->add_option("-o,--output", rep.output_path, "The report (HTML)")->required();
  report_cmd->add_flag("--quiet", rep.quiet, "Do not print the report's path");

  cli::ExportOptions exp;
  CLI::App* export_cmd =
      app.add_subcommand("export", "Write RUN.xdmf beside results files (ParaView, meshio)");
  export_cmd
      ->add_option("files", exp.inputs, "Run files, or curve files of vekta protocol (their cases)")
      ->required();
  export_cmd->add_flag("--json", exp.json, "Print a JSON summary on stdout");
  export_cmd->add_flag("--quiet", exp.quiet, "Print nothing on success");

#ifdef VEKTA_HAVE_RENDER
  render::RenderOptions rend;
  CLI::App* render_cmd = render::add_render_subcommand(app, rend);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  // mpirun ends a job by SIGTERM (Ctrl-C, or a rank that died): every rank checkpoints its running
  // cases as on Ctrl-C, if Open MPI's grace before SIGKILL allows.
  if (*protocol && cli::launched_by_mpirun()) std::signal(SIGTERM, on_sigint);
  try {
    if (*simulate) return cli::run_simulate(sim);
    if (*protocol) return cli::run_protocol_command(prot);
    if (*fit_cmd) return cli::run_fit_command(fit);
    if (*plot_cmd) return cli::run_plot_command(plot);
    if (*bench_cmd) return cli::run_bench_command(bench);
    if (*export_cmd) return cli::run_export_command(exp);
    if (*report_cmd) return cli::run_report_command(rep);
#ifdef VEKTA_HAVE_RENDER
    if (*render_cmd) return render::run_render(rend);
#endif
  } catch (const InputError& e) {
    std::cerr << "vekta: error: " << e.what() << "\n";
    return cli::exit_after_error(kExitBadInput);
  } catch (const NumericalError& e) {
    std::cerr << "vekta: " << e.what() << "\n";
    return cli::exit_after_error(kExitNumerical);
  } catch (const std::exception& e) {
    std::cerr << "vekta: internal error: " << e.what() << "\n";
    return cli::exit_after_error(1);
  }
  return kExitOk;
}
