#include "cli/simulate.hpp"

#include <iostream>

#include "cli/export.hpp"

#include "analysis/shape_diagnostics.hpp"
#include "config/scene_config.hpp"
#include "core/errors.hpp"
#include "dynamics/run_file.hpp"
#include "dynamics/simulation.hpp"
#include "geometry/reference_shape.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {
namespace {

/// Name of the unit lengths are reported in: R0 for erythrocytes, the radius for spheres.
std::string report_unit(const config::CellConfig& cell) {
  if (geometry::is_erythrocyte(cell.shape)) return "R0";
  return cell.shape == geometry::ShapeKind::sphere ? "radius" : "l";
}

void write_diagnostics(io::H5File& h5, const std::string& group,
                       const analysis::ShapeDiagnostics& d) {
  const nlohmann::json j = analysis::to_json(d);
  for (const auto& [k, v] : j.items()) h5.write_scalar(group + "/" + k, v.get<double>());
}

/// A static scene (t_end = 0): geometry and diagnostics only.
int run_static(const config::SceneConfig& scene, const SimulateOptions& opt) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(scene.mesh.elements),
                                   scene.mesh.points);
  const geometry::ReferenceShape shape = config::reference_shape(scene.cell);
  const Eigen::Matrix3Xd x = geometry::place_shape(
      mesh, shape, geometry::tilt_and_roll(scene.cell.tilt_deg, scene.cell.roll_deg));
  const units::LengthScales& scales = shape.scales();
  const analysis::ShapeDiagnostics initial =
      analysis::shape_diagnostics(mesh, x).scaled(scales.to_R0());

  {
    io::H5File h5(opt.output_path, io::H5File::Mode::create);
    h5.set_attribute("/", "status", "incomplete");
    dynamics::write_run_header(h5, scene, mesh, scales, x);
    const double t0 = 0.0;
    h5.write_doubles("/frames/t", &t0, {1});
    h5.write_doubles("/frames/x", x.data(),
                     {1, static_cast<hsize_t>(mesh.n_elements()), static_cast<hsize_t>(mesh.n_b()),
                      static_cast<hsize_t>(mesh.n_b()), 3});
    write_diagnostics(h5, "/diagnostics/initial", initial);
    h5.set_attribute("/units", "length_unit", report_unit(scene.cell));
    h5.set_attribute("/", "status", "complete");
  }

  nlohmann::json summary;
  summary["status"] = "complete";
  summary["output"] = opt.output_path;
  summary["xdmf"] = write_xdmf_after_run(opt.output_path);
  summary["initial"] = analysis::to_json(initial);
  summary["initial"]["length_unit"] = report_unit(scene.cell);
  summary["scales"] = {
      {"a_eq_um", scales.a_eq_um}, {"R0_um", scales.R0_um}, {"solver_unit_um", scales.unit_um}};
  summary["mesh"] = {
      {"elements", mesh.n_elements()}, {"points", mesh.n_b()}, {"nodes", mesh.n_nodes()}};
  if (opt.json) {
    std::cout << summary.dump(2) << "\n";
  } else if (!opt.quiet) {
    const auto& e = initial.ellipsoid;
    std::cout << "vekta simulate: " << geometry::to_string(scene.cell.shape)
              << ", N_E = " << mesh.n_elements() << ", N_B = " << mesh.n_b() << "\n"
              << "  area " << initial.area << ", volume " << initial.volume << " ("
              << report_unit(scene.cell) << " units)\n"
              << "  L " << e.L << "  W " << e.W << "  S " << e.S << "  D " << e.D << "  D_xy "
              << e.D_xy << "  phi " << e.phi_deg << " deg\n"
              << "  wrote " << opt.output_path << "\n";
  }
  return kExitOk;
}

nlohmann::json record_json(const dynamics::StepRecord& r, const std::string& unit) {
  nlohmann::json j = dynamics::summary_json(r);
  j["length_unit"] = unit;
  return j;
}

/// A time-dependent scene: the SBE dynamics, with checkpoints.
int run_dynamic(const config::SceneConfig& scene, const SimulateOptions& opt, bool resume) {
  dynamics::Simulation sim(scene);
  dynamics::RunOptions ro;
  ro.output_path = resume ? opt.resume_path : opt.output_path;
  ro.resume = resume;
  ro.quiet = opt.quiet;  // progress goes to stderr, so it does not disturb --json on stdout
  ro.interrupted = opt.interrupted;
  const dynamics::RunOutcome out = sim.run(ro);
  const std::string unit = report_unit(scene.cell);
  nlohmann::json summary;
  summary["status"] = dynamics::to_string(out.status);
  if (out.already_complete) summary["already_complete"] = true;
  summary["output"] = ro.output_path;
  summary["xdmf"] = write_xdmf_after_run(ro.output_path);
  summary["initial"] = record_json(out.initial, unit);
  summary["initial"].erase("t");
  summary["final"] = record_json(out.final, unit);
  summary["steps"] = out.steps;
  summary["wall_seconds"] = out.wall_seconds;
  summary["evaluations"] = out.evaluations;
  summary["solver"] = {
      {"symmetry", sim.symmetry().name()},
      {"response", std::string(names::name_of(config::kResponseSolveNames, scene.solver.response))},
      {"solves", out.solver.solves},
      {"gmres_iterations", out.solver.iterations},
      {"double_layer_applications", out.solver.applications},
      {"factorisations", out.solver.factorisations},
      {"iterations_median", out.solver.iteration_quantile(0.5)},
      {"iterations_p95", out.solver.iteration_quantile(0.95)}};
  summary["mesh"] = {{"elements", sim.mesh().n_elements()}, {"points", sim.mesh().n_b()}};
  if (!out.failure.empty()) summary["failure"] = out.failure;
  if (scene.flow.type == config::FlowKind::shear && scene.time.t_end > 0) {
    const analysis::SteadyState& st = out.steady;
    summary["steady"] = dynamics::steady_json(st);
    summary["steady"]["length_unit"] = unit;
  }
  if (opt.json) std::cout << summary.dump(2) << "\n";
  if (out.status == dynamics::RunStatus::failed) {
    std::cerr << "vekta: " << out.failure << "\n  results up to t = " << out.final.t
              << " are kept in " << ro.output_path << " (marked incomplete)\n";
    return kExitNumerical;
  }
  if (out.status == dynamics::RunStatus::interrupted) {
    std::cerr << "vekta: interrupted at t = " << out.final.t
              << "; resume with: vekta simulate --resume " << ro.output_path << "\n";
    return kExitInterrupted;
  }
  if (out.already_complete) {
    if (!opt.quiet)
      std::cerr << "vekta simulate: " << ro.output_path
                << " is already complete at t = " << out.final.t
                << "; nothing to run (--t-end T continues it to T)\n";
    return kExitOk;
  }
  if (!opt.json && !opt.quiet)
    std::cout << "vekta simulate: t = " << out.final.t << " in " << out.steps << " steps, "
              << out.wall_seconds << " s; D = " << out.final.D << ", D_xy = " << out.final.D_xy
              << "; wrote " << ro.output_path << "\n";
  return kExitOk;
}

}  // namespace

int run_simulate(const SimulateOptions& opt) {
  // --t-end sets the end time and makes it the stop rule.
  const auto with_t_end = [&](config::SceneConfig scene) {
    if (opt.t_end > 0.0) {
      scene.time.t_end = opt.t_end;
      scene.time.until = config::StopRule::t_end;
    }
    return scene;
  };
  if (!opt.resume_path.empty()) {
    std::string text;
    {
      io::H5File h5(opt.resume_path, io::H5File::Mode::read_only);
      if (!h5.exists("/checkpoint/scalars"))
        throw InputError(opt.resume_path, "/checkpoint", "", "no checkpoint to resume from");
      text = h5.read_string("/scene/text");
    }
    return run_dynamic(with_t_end(config::parse_scene(text, opt.resume_path + ":/scene/text")), opt,
                       true);
  }
  if (opt.scene_path.empty())
    throw InputError("(command line)", "scene", "", "a scene file or --resume RUN.h5 is required");
  const config::SceneConfig scene = with_t_end(config::load_scene(opt.scene_path));
  if (scene.time.t_end == 0.0) return run_static(scene, opt);
  return run_dynamic(scene, opt, false);
}

}  // namespace vekta::cli
