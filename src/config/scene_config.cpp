#include "config/scene_config.hpp"

#include <sstream>
#include <stdexcept>

#include "geometry/topology.hpp"
#include "io/toml_reader.hpp"
#include "stokes/options.hpp"

namespace vekta::config {

namespace {

/// A key of kMovedToNumerics set in its old table: the error says where it went.
void reject_moved_keys(const io::TableReader& r, const std::string& table) {
  for (const MovedKey& m : kMovedToNumerics)
    if (table == m.table && r.has(m.key))
      r.fail(m.key, r.value_text(m.key), std::string("moved to [numerics] ") + m.numerics_key);
}

CellConfig read_cell(io::TableReader r) {
  CellConfig c;
  c.shape = r.choice("shape", c.shape, geometry::kShapeNames);
  c.law = r.choice("law", c.law, mechanics::kLawNames);
  if (c.law == mechanics::LawKind::mooney_rivlin) {
    if (r.has("C"))
      r.fail(
          "C", r.value_text("C"),
          "law = \"mooney_rivlin\" takes its parameter as psi (in [0, 1]): use psi instead of C");
    c.psi = r.number("psi", c.psi, 0.0, 1.0);
  } else {
    if (r.has("psi"))
      r.fail("psi", r.value_text("psi"),
             "psi is the parameter of law = \"mooney_rivlin\"; law = \"" + to_string(c.law) +
                 "\" takes C");
    c.C = r.positive("C", c.C, 1e6);
  }
  c.tilt_deg = r.number("tilt_deg", c.tilt_deg, -90.0, 90.0);
  c.roll_deg = r.number("roll_deg", c.roll_deg, -90.0, 90.0);
  const std::vector<double> axes = r.numbers("axes", {c.axes[0], c.axes[1], c.axes[2]}, 1e-6, 1e6);
  if (axes.size() != 3) r.fail("axes", "", "expected three semi-axes [a, b, c]");
  c.axes = {axes[0], axes[1], axes[2]};
  c.length_unit = r.choice("length_unit", c.length_unit, units::kErythrocyteLengthNames);
  c.bending_modulus = r.number("bending_modulus", c.bending_modulus, 0.0, 10.0);
  r.finish();
  return c;
}

FlowConfig read_flow(io::TableReader r) {
  FlowConfig f;
  f.type = r.choice("type", f.type, kFlowNames);
  f.capillary_number = r.number("capillary_number", f.capillary_number, 0.0, 1e4);
  f.viscosity_ratio = r.positive("viscosity_ratio", f.viscosity_ratio, 1e4);
  if (r.has("ca_schedule")) {
    const std::vector<double> flat = r.flat_pairs("ca_schedule", 0.0, 1e6);
    for (size_t k = 0; k + 1 < flat.size(); k += 2)
      f.ca_schedule.emplace_back(flat[k], flat[k + 1]);
    if (f.ca_schedule.front().first != 0.0)
      r.fail("ca_schedule", "", "the first step must be at t = 0");
    for (size_t k = 1; k < f.ca_schedule.size(); ++k)
      if (f.ca_schedule[k].first <= f.ca_schedule[k - 1].first)
        r.fail("ca_schedule", "", "step times must increase");
    f.capillary_number = f.ca_schedule.front().second;
  }
  f.follow_centroid = r.boolean("follow_centroid", f.type == FlowKind::extensional);
  r.finish();
  return f;
}

MeshConfig read_mesh(io::TableReader r) {
  MeshConfig m;
  m.elements = r.integer("elements", m.elements, geometry::Topology::kMinElements,
                         geometry::Topology::kMaxElements);
  if (!geometry::Topology::supported(m.elements))
    r.fail("elements", std::to_string(m.elements),
           "must be " + geometry::Topology::element_counts());
  m.points = r.integer("points", m.points, 4, stokes::kMaxPoints);
  r.finish();
  return m;
}

TimeConfig read_time(io::TableReader r) {
  reject_moved_keys(r, "time");
  TimeConfig t;
  t.t_end = r.number("t_end", t.t_end, 0.0, 1e6);
  t.scheme = r.choice("scheme", t.scheme, kTimeSchemeNames);
  t.dt = r.positive("dt", t.dt, 1.0);
  t.tolerance = r.positive("tolerance", t.tolerance, 1.0);
  t.until = r.choice("until", t.until, kStopRuleNames);
  t.steady_tolerance = r.positive("steady_tolerance", t.steady_tolerance, 1.0);
  t.fsal = r.boolean("fsal", t.fsal);
  t.steady_test = r.choice("steady_test", t.steady_test, analysis::kSteadyTestNames);
  r.finish();
  return t;
}

PrestressConfig read_prestress(io::TableReader r, geometry::ShapeKind shape) {
  reject_moved_keys(r, "prestress");
  PrestressConfig p;
  p.mode = geometry::is_erythrocyte(shape) ? PrestressMode::adaptive : PrestressMode::off;
  p.mode = r.choice("mode", p.mode, kPrestressModeNames);
  p.form = r.choice("form", p.form, kPrestressFormNames);
  const bool tension = p.form == mechanics::PrestressForm::tension;
  // α is a stretch factor - 1, or with the tension form a tension in units of G_s.
  p.alpha = tension ? r.number("alpha", p.alpha, -1e3, 1e3) : r.number("alpha", p.alpha, -0.5, 1.0);
  p.controller = r.choice("controller", p.controller, kAreaControlNames);
  if (tension && p.mode == PrestressMode::adaptive && p.controller == AreaControl::pid)
    r.fail("controller", "pid",
           "the PID's gains are the dissertation's, for form = \"stretch\"; with form = "
           "\"tension\" use controller = \"constraint\"");
  p.relaxation_time = r.positive("relaxation_time", p.relaxation_time, 1e3);
  r.finish();
  return p;
}

SolverConfig read_solver(io::TableReader r) {
  reject_moved_keys(r, "solver");
  SolverConfig s;
  s.gmres_tolerance = r.number("gmres_tolerance", s.gmres_tolerance, 1e-15, 1e-2);
  s.symmetry = r.choice("symmetry", s.symmetry, kSymmetryNames);
  s.precondition = r.choice("preconditioner", s.precondition, kPreconditionerNames);
  s.response = r.choice("response", s.response, kResponseSolveNames);
  r.finish();
  return s;
}

NumericsConfig read_numerics(io::TableReader r, geometry::ShapeKind shape) {
  NumericsConfig n;
  n.stability = r.positive("stability", n.stability, 100.0);
  n.prestress_max_dt = r.number("prestress_max_dt", n.prestress_max_dt, 0.0, 1.0);
  n.prestress_max_dt_per_sqrt_ca =
      r.positive("prestress_max_dt_per_sqrt_ca", n.prestress_max_dt_per_sqrt_ca, 1.0);
  n.gmres_restart = r.integer("gmres_restart", n.gmres_restart, 5, 1000);
  n.gmres_max_iterations = r.integer("gmres_max_iterations", n.gmres_max_iterations, 10, 100000);
  n.preconditioner_refresh = r.integer("preconditioner_refresh", n.preconditioner_refresh, 1, 1000);
  n.deflate = r.boolean("deflate", n.deflate);
  n.singular_radial = r.integer("singular_radial", n.singular_radial, 2, 64);
  n.singular_angular = r.integer("singular_angular", n.singular_angular, 2, 64);
  if ((n.singular_radial > 0) != (n.singular_angular > 0))
    r.fail(n.singular_radial > 0 ? "singular_angular" : "singular_radial", "(missing)",
           "give both singular_radial and singular_angular (the fixed Duffy rule), or neither (the "
           "sized rule)");
  n.smoothing = r.boolean("smoothing", n.smoothing);
  // The C0 hinge penalty on normal jumps across element edges (mechanics/membrane.hpp).
  if (geometry::is_erythrocyte(shape)) n.hinge_penalty = kErythrocyteHingePenalty;
  n.hinge_penalty = r.number("hinge_penalty", n.hinge_penalty, 0.0, kMaxHingePenalty);
  n.hinge_from_rest = r.choice("hinge_reference", n.hinge_from_rest, kHingeReferenceNames);
  if (geometry::is_erythrocyte(shape)) n.volume_correction = true;
  n.volume_correction = r.boolean("volume_correction", n.volume_correction);
  n.volume_drift = r.positive("volume_drift", n.volume_drift, 1.0);
  n.area_drift = r.positive("area_drift", n.area_drift, 10.0);
  r.finish();
  return n;
}

OutputConfig read_output(io::TableReader r) {
  OutputConfig o;
  o.frame_interval = r.positive("frame_interval", o.frame_interval, 1e6);
  o.checkpoint_interval = r.positive("checkpoint_interval", o.checkpoint_interval, 1e6);
  r.finish();
  return o;
}

SceneConfig read_scene(const toml::table& root, const std::string& label) {
  SceneConfig s;
  s.source_path = label;
  io::TableReader top(label, "", &root);
  s.cell = read_cell(io::TableReader(label, "cell", top.subtable("cell")));
  s.flow = read_flow(io::TableReader(label, "flow", top.subtable("flow")));
  s.mesh = read_mesh(io::TableReader(label, "mesh", top.subtable("mesh")));
  s.time = read_time(io::TableReader(label, "time", top.subtable("time")));
  s.prestress =
      read_prestress(io::TableReader(label, "prestress", top.subtable("prestress")), s.cell.shape);
  s.solver = read_solver(io::TableReader(label, "solver", top.subtable("solver")));
  s.numerics =
      read_numerics(io::TableReader(label, "numerics", top.subtable("numerics")), s.cell.shape);
  s.output = read_output(io::TableReader(label, "output", top.subtable("output")));
  if (top.has("monitor")) {  // removed: its limits are in [numerics]
    reject_moved_keys(io::TableReader(label, "monitor", top.subtable("monitor")), "monitor");
    top.fail("monitor", "",
             "the [monitor] table was removed: volume_drift and area_drift are in [numerics]");
  }
  top.finish();
  return s;
}

}  // namespace

SceneConfig parse_scene(const std::string& text, const std::string& label) {
  SceneConfig s = read_scene(io::parse_toml_text(text, label), label);
  s.text = text;
  return s;
}

SceneConfig load_scene(const std::string& path) {
  std::string text;
  const toml::table root = io::parse_toml_file(path, &text);
  SceneConfig s = read_scene(root, path);
  s.text = text;
  return s;
}

nlohmann::json to_json(const SceneConfig& s) {
  using nlohmann::json;
  json j;
  const char* c_key = s.cell.law == mechanics::LawKind::mooney_rivlin ? "psi" : "C";
  j["cell"] = {{"shape", geometry::to_string(s.cell.shape)},
               {"law", to_string(s.cell.law)},
               {c_key, law_parameter(s.cell)},
               {"tilt_deg", s.cell.tilt_deg},
               {"roll_deg", s.cell.roll_deg},
               {"axes", s.cell.axes},
               {"length_unit", units::to_string(s.cell.length_unit)},
               {"bending_modulus", s.cell.bending_modulus}};
  j["flow"] = {{"type", to_string(s.flow.type)},
               {"capillary_number", s.flow.capillary_number},
               {"viscosity_ratio", s.flow.viscosity_ratio},
               {"ca_schedule", s.flow.ca_schedule},
               {"follow_centroid", s.flow.follow_centroid}};
  j["mesh"] = {{"elements", s.mesh.elements}, {"points", s.mesh.points}};
  j["time"] = {{"t_end", s.time.t_end},
               {"scheme", to_string(s.time.scheme)},
               {"dt", s.time.dt},
               {"tolerance", s.time.tolerance},
               {"until", to_string(s.time.until)},
               {"fsal", s.time.fsal},
               {"steady_tolerance", s.time.steady_tolerance},
               {"steady_test", analysis::to_string(s.time.steady_test)}};
  j["prestress"] = {{"mode", to_string(s.prestress.mode)},
                    {"alpha", s.prestress.alpha},
                    {"controller", to_string(s.prestress.controller)},
                    {"form", std::string(names::name_of(kPrestressFormNames, s.prestress.form))},
                    {"relaxation_time", s.prestress.relaxation_time}};
  j["solver"] = {
      {"gmres_tolerance", s.solver.gmres_tolerance},
      {"symmetry", to_string(s.solver.symmetry)},
      {"preconditioner", std::string(names::name_of(kPreconditionerNames, s.solver.precondition))},
      {"response", std::string(names::name_of(kResponseSolveNames, s.solver.response))}};
  const NumericsConfig& n = s.numerics;
  j["numerics"] = {
      {"stability", n.stability},
      {"prestress_max_dt", n.prestress_max_dt},
      {"prestress_max_dt_per_sqrt_ca", n.prestress_max_dt_per_sqrt_ca},
      {"gmres_restart", n.gmres_restart},
      {"gmres_max_iterations", n.gmres_max_iterations},
      {"preconditioner_refresh", n.preconditioner_refresh},
      {"deflate", n.deflate},
      {"singular_radial", n.singular_radial},
      {"singular_angular", n.singular_angular},
      {"smoothing", n.smoothing},
      {"hinge_penalty", n.hinge_penalty},
      {"hinge_reference", std::string(names::name_of(kHingeReferenceNames, n.hinge_from_rest))},
      {"volume_correction", n.volume_correction},
      {"volume_drift", n.volume_drift},
      {"area_drift", n.area_drift}};
  j["output"] = {{"frame_interval", s.output.frame_interval},
                 {"checkpoint_interval", s.output.checkpoint_interval}};
  return j;
}

double law_parameter(const CellConfig& cell) {
  return cell.law == mechanics::LawKind::mooney_rivlin ? cell.psi : cell.C;
}

geometry::ReferenceShape reference_shape(const CellConfig& cell) {
  switch (cell.shape) {
    case geometry::ShapeKind::sphere:
      return geometry::ReferenceShape::sphere(1.0);  // the radius is the unit
    case geometry::ShapeKind::ellipsoid:
      return geometry::ReferenceShape::ellipsoid(cell.axes[0], cell.axes[1], cell.axes[2]);
    case geometry::ShapeKind::biconcave:
    case geometry::ShapeKind::biconcave_swollen:
      return geometry::ReferenceShape::erythrocyte(cell.shape, cell.length_unit);
  }
  throw std::logic_error("reference_shape: unknown shape");
}

}  // namespace vekta::config
