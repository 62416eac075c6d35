#include "dynamics/run_file.hpp"

#include "core/errors.hpp"

#include <stdexcept>

namespace vekta::dynamics {
namespace {

std::vector<hsize_t> node_field_shape(const geometry::SurfaceMesh& mesh, hsize_t components) {
  std::vector<hsize_t> s{static_cast<hsize_t>(mesh.n_elements()), static_cast<hsize_t>(mesh.n_b()),
                         static_cast<hsize_t>(mesh.n_b())};
  if (components > 1) s.push_back(components);
  return s;
}

}  // namespace

void write_run_header(io::H5File& h5, const config::SceneConfig& scene,
                      const geometry::SurfaceMesh& mesh, const units::LengthScales& scales,
                      const Eigen::Matrix3Xd& x_ref, const stokes::Symmetry* symmetry) {
  h5.write_string("/scene/text", scene.text);
  io::stamp_provenance(h5);
  h5.set_attribute("/", "symmetry", symmetry ? symmetry->name() : "none");
  h5.write_string("/scene/resolved", config::to_json(scene).dump(2));
  h5.write_scalar("/mesh/n_elements", mesh.n_elements());
  h5.write_scalar("/mesh/n_b", mesh.n_b());
  h5.write_scalar("/mesh/length_to_R0", scales.to_R0());
  h5.write_doubles("/mesh/reference_nodes", x_ref.data(), node_field_shape(mesh, 3));
  h5.write_scalar("/units/a_eq_um", scales.a_eq_um);
  h5.write_scalar("/units/R0_um", scales.R0_um);
  h5.write_scalar("/units/solver_unit_um", scales.unit_um);
}

void append_timeseries(io::H5File& h5, const StepRecord& r) {
  const std::vector<double> v = values(r);
  const auto& names = step_record_names();
  for (size_t k = 0; k < names.size(); ++k) h5.append_row("/timeseries/" + names[k], &v[k]);
}

void append_frame(io::H5File& h5, const Simulation& sim, double t, double alpha,
                  const Eigen::Matrix3Xd& x, const mechanics::MembraneState& m) {
  const geometry::SurfaceMesh& mesh = sim.mesh();
  h5.append_row("/frames/t", &t);
  h5.append_row("/frames/alpha", &alpha);
  h5.append_row("/frames/x", x.data(), node_field_shape(mesh, 3));
  h5.append_row("/frames/tension_max", m.tension_max.data(), node_field_shape(mesh, 1));
  h5.append_row("/frames/tension_min", m.tension_min.data(), node_field_shape(mesh, 1));
  const Eigen::VectorXd dilation = m.stretch1.cwiseProduct(m.stretch2);
  h5.append_row("/frames/area_dilation", dilation.data(), node_field_shape(mesh, 1));
}

void write_checkpoint(io::H5File& h5, const RunState& s) {
  const hsize_t n = static_cast<hsize_t>(s.x.cols());
  h5.replace_doubles("/checkpoint/x", s.x.data(), {n, 3});
  h5.replace_doubles("/checkpoint/u", s.u.data(), {n, 3});
  if (s.du.cols() == s.x.cols()) h5.replace_doubles("/checkpoint/du", s.du.data(), {n, 3});
  const double scalars[] = {s.t,
                            static_cast<double>(s.step),
                            s.dt_next,
                            s.step_ratio,
                            s.prestress.alpha,
                            s.prestress.e1,
                            s.prestress.e2,
                            static_cast<double>(s.prestress.steps),
                            s.next_frame_t,
                            s.next_checkpoint_t,
                            static_cast<double>(h5.rows("/timeseries/t")),
                            static_cast<double>(h5.rows("/frames/t"))};
  h5.replace_doubles("/checkpoint/scalars", scalars, {12});
  h5.flush();
}

RunState read_checkpoint(const io::H5File& h5, int n_nodes) {
  RunState s;
  const std::vector<double> x = h5.read_doubles("/checkpoint/x");
  const std::vector<double> u = h5.read_doubles("/checkpoint/u");
  const std::vector<double> c = h5.read_doubles("/checkpoint/scalars");
  const size_t n3 = 3 * static_cast<size_t>(n_nodes);
  const auto check = [&](const char* dataset, size_t got, size_t want, const char* what) {
    if (got != want)
      throw InputError(h5.path(), dataset, std::to_string(got) + " values",
                       "expected " + std::to_string(want) + " (" + what + ")");
  };
  check("/checkpoint/x", x.size(), n3, "3 per node of the mesh");
  check("/checkpoint/u", u.size(), n3, "3 per node of the mesh");
  check("/checkpoint/scalars", c.size(), 12, "the checkpoint's scalars");
  s.x = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, n_nodes);
  s.u = Eigen::Map<const Eigen::Matrix3Xd>(u.data(), 3, n_nodes);
  s.du = Eigen::Matrix3Xd::Zero(3, n_nodes);
  if (h5.exists("/checkpoint/du")) {
    const std::vector<double> du = h5.read_doubles("/checkpoint/du");
    if (du.size() == n3) s.du = Eigen::Map<const Eigen::Matrix3Xd>(du.data(), 3, n_nodes);
  }
  s.t = c[0];
  s.step = static_cast<long>(c[1]);
  s.dt_next = c[2];
  s.step_ratio = c[3];
  s.prestress = {c[4], c[5], c[6], static_cast<int>(c[7])};
  s.next_frame_t = c[8];
  s.next_checkpoint_t = c[9];
  return s;
}

RunState read_checkpoint(const io::H5File& h5) {
  const size_t values = h5.read_doubles("/checkpoint/x").size();
  if (values == 0 || values % 3 != 0)
    throw InputError(h5.path(), "/checkpoint/x", std::to_string(values) + " values",
                     "not a set of node positions (3 per node)");
  return read_checkpoint(h5, static_cast<int>(values / 3));
}

void write_steady(io::H5File& h5, const analysis::SteadyState& st) {
  for (const analysis::SteadyField& f : analysis::kSteadyFields)
    h5.replace_doubles(std::string("/steady/") + f.name, &(st.*f.member), {});
  const double periods = st.periods, converged = st.converged ? 1.0 : 0.0;
  h5.replace_doubles("/steady/periods", &periods, {});
  h5.replace_doubles("/steady/converged", &converged, {});
  h5.set_attribute("/steady", "regime", analysis::to_string(st.regime));
}

analysis::SteadyState read_steady(const io::H5File& h5) {
  analysis::SteadyState st;
  auto value = [&](const std::string& name) {
    const std::string path = "/steady/" + name;
    return h5.exists(path) ? h5.read_doubles(path)[0] : 0.0;  // a field older files lack: 0
  };
  for (const analysis::SteadyField& f : analysis::kSteadyFields) st.*f.member = value(f.name);
  st.periods = static_cast<int>(value("periods"));
  st.converged = value("converged") != 0.0;
  st.regime = names::value_of(analysis::kRegimeNames, h5.attribute("/steady", "regime"), h5.path(),
                              "/steady regime");
  return st;
}

nlohmann::json steady_json(const analysis::SteadyState& st) {
  nlohmann::json j;
  for (const analysis::SteadyField& f : analysis::kSteadyFields) j[f.name] = st.*f.member;
  j["regime"] = analysis::to_string(st.regime);
  j["periods"] = st.periods;
  j["converged"] = st.converged;
  return j;
}

void truncate_to_checkpoint(io::H5File& h5) {
  const std::vector<double> c = h5.read_doubles("/checkpoint/scalars");
  const auto rows = static_cast<hsize_t>(c[10]), frames = static_cast<hsize_t>(c[11]);
  for (const std::string& name : step_record_names()) h5.truncate_rows("/timeseries/" + name, rows);
  for (const char* f : {"/frames/t", "/frames/alpha", "/frames/x", "/frames/tension_max",
                        "/frames/tension_min", "/frames/area_dilation"})
    if (h5.exists(f)) h5.truncate_rows(f, frames);
}

}  // namespace vekta::dynamics
