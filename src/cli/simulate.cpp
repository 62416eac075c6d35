#include "cli/simulate.hpp"

#include <iostream>

#include "analysis/shape_diagnostics.hpp"
#include "config/scene_config.hpp"
#include "geometry/build.hpp"
#include "io/errors.hpp"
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

}  // namespace

int run_simulate(const SimulateOptions& opt) {
  const config::SceneConfig scene = config::load_scene(opt.scene_path);
  if (scene.time.t_end > 0.0)
    throw InputError(opt.scene_path, "[time] t_end", std::to_string(scene.time.t_end),
                     "time evolution is not available in this build; only t_end = 0 "
                     "(a static scene) can be run");

  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(scene.mesh.elements),
                                   scene.mesh.points);
  const geometry::ReferenceShape shape = config::reference_shape(scene.cell);
  const Eigen::Matrix3Xd x =
      geometry::place_shape(mesh, shape, geometry::tilt_in_shear_plane(scene.cell.tilt_deg));
  const units::LengthScales& scales = shape.scales();
  const analysis::ShapeDiagnostics initial =
      analysis::shape_diagnostics(mesh, x).scaled(scales.to_R0());

  io::H5File h5(opt.output_path, io::H5File::Mode::create);
  h5.set_attribute("/", "status", "incomplete");
  h5.write_string("/scene/text", scene.text);
  h5.write_string("/scene/resolved", config::to_json(scene).dump(2));
  h5.write_doubles("/mesh/reference_nodes", x.data(),
                   {static_cast<hsize_t>(mesh.n_elements()), static_cast<hsize_t>(mesh.n_b()),
                    static_cast<hsize_t>(mesh.n_b()), 3});
  h5.write_scalar("/mesh/n_elements", mesh.n_elements());
  h5.write_scalar("/mesh/n_b", mesh.n_b());
  h5.write_scalar("/mesh/length_to_R0", scales.to_R0());
  const double t0 = 0.0;
  h5.write_doubles("/frames/t", &t0, {1});
  h5.write_doubles("/frames/x", x.data(),
                   {1, static_cast<hsize_t>(mesh.n_elements()), static_cast<hsize_t>(mesh.n_b()),
                    static_cast<hsize_t>(mesh.n_b()), 3});
  write_diagnostics(h5, "/diagnostics/initial", initial);
  h5.write_scalar("/units/a_eq_um", scales.a_eq_um);
  h5.write_scalar("/units/R0_um", scales.R0_um);
  h5.write_scalar("/units/solver_unit_um", scales.unit_um);
  h5.set_attribute("/units", "length_unit", report_unit(scene.cell));
  h5.set_attribute("/", "status", "complete");

  nlohmann::json summary;
  summary["status"] = "complete";
  summary["output"] = opt.output_path;
  summary["initial"] = analysis::to_json(initial);
  summary["initial"]["length_unit"] = report_unit(scene.cell);
  summary["scales"] = {{"a_eq_um", scales.a_eq_um},
                       {"R0_um", scales.R0_um},
                       {"solver_unit_um", scales.unit_um}};
  summary["mesh"] = {{"elements", mesh.n_elements()}, {"points", mesh.n_b()},
                     {"nodes", mesh.n_nodes()}};
  if (opt.json) {
    std::cout << summary.dump(2) << "\n";
  } else if (!opt.quiet) {
    const auto& e = initial.ellipsoid;
    std::cout << "vekta simulate: " << geometry::to_string(scene.cell.shape) << ", N_E = "
              << mesh.n_elements() << ", N_B = " << mesh.n_b() << "\n"
              << "  area " << initial.area << ", volume " << initial.volume << " ("
              << report_unit(scene.cell) << " units)\n"
              << "  L " << e.L << "  W " << e.W << "  S " << e.S << "  D " << e.D << "  D_xy "
              << e.D_xy << "  phi " << e.phi_deg << " deg\n"
              << "  wrote " << opt.output_path << "\n";
  }
  return kExitOk;
}

}  // namespace vekta::cli
