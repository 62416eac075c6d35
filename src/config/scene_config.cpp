#include "config/scene_config.hpp"

#include <sstream>
#include <stdexcept>

#include "io/toml_reader.hpp"
#include "stokes/options.hpp"

namespace vekta::config {

LawKind law_kind_from_name(const std::string& name) {
  if (name == "skalak") return LawKind::skalak;
  if (name == "neo_hookean") return LawKind::neo_hookean;
  if (name == "mooney_rivlin") return LawKind::mooney_rivlin;
  throw std::invalid_argument("expected one of skalak, neo_hookean, mooney_rivlin");
}

FlowKind flow_kind_from_name(const std::string& name) {
  if (name == "shear") return FlowKind::shear;
  if (name == "extensional") return FlowKind::extensional;
  if (name == "quiescent") return FlowKind::quiescent;
  throw std::invalid_argument("expected shear, extensional or quiescent");
}

std::string to_string(LawKind k) {
  switch (k) {
    case LawKind::skalak: return "skalak";
    case LawKind::neo_hookean: return "neo_hookean";
    case LawKind::mooney_rivlin: return "mooney_rivlin";
  }
  return "?";
}

std::string to_string(FlowKind k) {
  switch (k) {
    case FlowKind::shear: return "shear";
    case FlowKind::extensional: return "extensional";
    case FlowKind::quiescent: return "quiescent";
  }
  return "?";
}

PrestressMode prestress_mode_from_name(const std::string& name) {
  if (name == "off") return PrestressMode::off;
  if (name == "fixed") return PrestressMode::fixed;
  if (name == "adaptive") return PrestressMode::adaptive;
  throw std::invalid_argument("expected off, fixed or adaptive");
}

std::string to_string(PrestressMode m) {
  switch (m) {
    case PrestressMode::off: return "off";
    case PrestressMode::fixed: return "fixed";
    case PrestressMode::adaptive: return "adaptive";
  }
  return "?";
}

AreaControl area_control_from_name(const std::string& name) {
  if (name == "constraint") return AreaControl::constraint;
  if (name == "pid") return AreaControl::pid;
  throw std::invalid_argument("expected constraint or pid");
}

std::string to_string(AreaControl c) { return c == AreaControl::constraint ? "constraint" : "pid"; }

SymmetryMode symmetry_mode_from_name(const std::string& name) {
  if (name == "auto") return SymmetryMode::automatic;
  if (name == "none") return SymmetryMode::none;
  throw std::invalid_argument("expected auto or none");
}

std::string to_string(SymmetryMode m) { return m == SymmetryMode::automatic ? "auto" : "none"; }

namespace {
bool precondition_from_name(const std::string& name) {
  if (name == "lu") return true;
  if (name == "none") return false;
  throw std::invalid_argument("expected lu or none");
}
bool hinge_from_rest_from_name(const std::string& name) {
  if (name == "rest") return true;
  if (name == "flat") return false;
  throw std::invalid_argument("expected rest or flat");
}
}  // namespace

TimeScheme time_scheme_from_name(const std::string& name) {
  if (name == "rk4") return TimeScheme::rk4;
  if (name == "adaptive") return TimeScheme::adaptive;
  if (name == "rkc") return TimeScheme::rkc;
  throw std::invalid_argument("expected rk4, adaptive or rkc");
}

std::string to_string(TimeScheme s) {
  switch (s) {
    case TimeScheme::rk4: return "rk4";
    case TimeScheme::adaptive: return "adaptive";
    case TimeScheme::rkc: return "rkc";
  }
  return "?";
}

StopRule stop_rule_from_name(const std::string& name) {
  if (name == "t_end") return StopRule::t_end;
  if (name == "steady") return StopRule::steady;
  throw std::invalid_argument("expected \"t_end\" or \"steady\"");
}

std::string to_string(StopRule r) { return r == StopRule::t_end ? "t_end" : "steady"; }

namespace {

CellConfig read_cell(io::TableReader r) {
  CellConfig c;
  c.shape = r.choice<geometry::ShapeKind>("shape", c.shape, geometry::shape_kind_from_name);
  c.law = r.choice<LawKind>("law", c.law, law_kind_from_name);
  if (c.law == LawKind::mooney_rivlin) {
    c.C = r.number("C", 1.0, 0.0, 1.0);  // Psi in [0, 1]
  } else {
    c.C = r.positive("C", c.C, 1e6);
  }
  c.tilt_deg = r.number("tilt_deg", c.tilt_deg, -90.0, 90.0);
  c.roll_deg = r.number("roll_deg", c.roll_deg, -90.0, 90.0);
  const std::vector<double> axes =
      r.numbers("axes", {c.axes[0], c.axes[1], c.axes[2]}, 1e-6, 1e6);
  if (axes.size() != 3) r.fail("axes", "", "expected three semi-axes [a, b, c]");
  c.axes = {axes[0], axes[1], axes[2]};
  c.length_unit = r.choice<units::ErythrocyteLength>("length_unit", c.length_unit,
                                                     units::erythrocyte_length_from_name);
  r.finish();
  return c;
}

FlowConfig read_flow(io::TableReader r) {
  FlowConfig f;
  f.type = r.choice<FlowKind>("type", f.type, flow_kind_from_name);
  f.capillary_number = r.number("capillary_number", f.capillary_number, 0.0, 1e4);
  f.viscosity_ratio = r.positive("viscosity_ratio", f.viscosity_ratio, 1e4);
  if (r.has("ca_schedule")) {
    const std::vector<double> flat = r.flat_pairs("ca_schedule", 0.0, 1e6);
    for (size_t k = 0; k + 1 < flat.size(); k += 2) f.ca_schedule.emplace_back(flat[k], flat[k + 1]);
    if (f.ca_schedule.front().first != 0.0)
      r.fail("ca_schedule", "", "the first step must be at t = 0");
    for (size_t k = 1; k < f.ca_schedule.size(); ++k)
      if (f.ca_schedule[k].first <= f.ca_schedule[k - 1].first)
        r.fail("ca_schedule", "", "step times must increase");
    f.capillary_number = f.ca_schedule.front().second;
  }
  r.finish();
  return f;
}

MeshConfig read_mesh(io::TableReader r) {
  MeshConfig m;
  m.elements = r.integer("elements", m.elements, 6, 14);
  if (m.elements != 6 && m.elements != 10 && m.elements != 14)
    r.fail("elements", std::to_string(m.elements), "must be 6, 10 or 14");
  m.points = r.integer("points", m.points, 4, stokes::kMaxPoints);
  r.finish();
  return m;
}

TimeConfig read_time(io::TableReader r) {
  TimeConfig t;
  t.t_end = r.number("t_end", t.t_end, 0.0, 1e6);
  t.scheme = r.choice<TimeScheme>("scheme", t.scheme, time_scheme_from_name);
  t.dt = r.positive("dt", t.dt, 1.0);
  t.tolerance = r.positive("tolerance", t.tolerance, 1.0);
  t.stability = r.positive("stability", t.stability, 100.0);
  t.until = r.choice<StopRule>("until", t.until, stop_rule_from_name);
  t.steady_tolerance = r.positive("steady_tolerance", t.steady_tolerance, 1.0);
  t.fsal = r.boolean("fsal", t.fsal);
  t.steady_test = r.choice<analysis::SteadyTest>("steady_test", t.steady_test, [](const std::string& n) {
    if (n == "section") return analysis::SteadyTest::section;
    if (n == "means") return analysis::SteadyTest::means;
    throw std::invalid_argument("expected section or means");
  });
  r.finish();
  return t;
}

PrestressConfig read_prestress(io::TableReader r, geometry::ShapeKind shape) {
  PrestressConfig p;
  p.mode = geometry::is_erythrocyte(shape) ? PrestressMode::adaptive : PrestressMode::off;
  p.mode = r.choice<PrestressMode>("mode", p.mode, prestress_mode_from_name);
  p.alpha = r.number("alpha", p.alpha, -0.5, 1.0);
  p.controller = r.choice<AreaControl>("controller", p.controller, area_control_from_name);
  p.relaxation_time = r.positive("relaxation_time", p.relaxation_time, 1e3);
  p.max_dt = r.number("max_dt", p.max_dt, 0.0, 1.0);
  p.max_dt_per_sqrt_ca = r.positive("max_dt_per_sqrt_ca", p.max_dt_per_sqrt_ca, 1.0);
  r.finish();
  return p;
}

SolverConfig read_solver(io::TableReader r, geometry::ShapeKind shape) {
  SolverConfig s;
  if (geometry::is_erythrocyte(shape)) {
    s.hinge_penalty = kErythrocyteHingePenalty;
    s.volume_correction = true;
  }
  s.gmres_tolerance = r.number("gmres_tolerance", s.gmres_tolerance, 1e-15, 1e-2);
  s.symmetry = r.choice<SymmetryMode>("symmetry", s.symmetry, symmetry_mode_from_name);
  s.precondition = r.choice<bool>("preconditioner", s.precondition, precondition_from_name);
  s.preconditioner_refresh = r.integer("preconditioner_refresh", s.preconditioner_refresh, 1, 1000);
  s.gmres_restart = r.integer("gmres_restart", s.gmres_restart, 5, 1000);
  s.gmres_max_iterations = r.integer("gmres_max_iterations", s.gmres_max_iterations, 10, 100000);
  s.hinge_penalty = r.number("hinge_penalty", s.hinge_penalty, 0.0, 100.0);
  s.hinge_from_rest = r.choice<bool>("hinge_reference", s.hinge_from_rest, hinge_from_rest_from_name);
  s.volume_correction = r.boolean("volume_correction", s.volume_correction);
  s.smoothing = r.boolean("smoothing", s.smoothing);
  s.deflate = r.boolean("deflate", s.deflate);
  s.singular_radial = r.integer("singular_radial", s.singular_radial, 2, 64);
  s.singular_angular = r.integer("singular_angular", s.singular_angular, 2, 64);
  if ((s.singular_radial > 0) != (s.singular_angular > 0))
    r.fail(s.singular_radial > 0 ? "singular_angular" : "singular_radial", "(missing)",
           "give both singular_radial and singular_angular (the fixed Duffy rule), or neither (the sized rule)");
  r.finish();
  return s;
}

OutputConfig read_output(io::TableReader r) {
  OutputConfig o;
  o.frame_interval = r.positive("frame_interval", o.frame_interval, 1e6);
  o.checkpoint_interval = r.positive("checkpoint_interval", o.checkpoint_interval, 1e6);
  r.finish();
  return o;
}

MonitorConfig read_monitor(io::TableReader r) {
  MonitorConfig m;
  m.volume_drift = r.positive("volume_drift", m.volume_drift, 1.0);
  m.area_drift = r.positive("area_drift", m.area_drift, 10.0);
  r.finish();
  return m;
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
  s.solver = read_solver(io::TableReader(label, "solver", top.subtable("solver")), s.cell.shape);
  s.output = read_output(io::TableReader(label, "output", top.subtable("output")));
  s.monitor = read_monitor(io::TableReader(label, "monitor", top.subtable("monitor")));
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
  j["cell"] = {{"shape", geometry::to_string(s.cell.shape)},
               {"law", to_string(s.cell.law)},
               {"C", s.cell.C},
               {"tilt_deg", s.cell.tilt_deg},
               {"roll_deg", s.cell.roll_deg},
               {"axes", s.cell.axes},
               {"length_unit", units::to_string(s.cell.length_unit)}};
  j["flow"] = {{"type", to_string(s.flow.type)},
               {"capillary_number", s.flow.capillary_number},
               {"viscosity_ratio", s.flow.viscosity_ratio},
               {"ca_schedule", s.flow.ca_schedule}};
  j["mesh"] = {{"elements", s.mesh.elements}, {"points", s.mesh.points}};
  j["time"] = {{"t_end", s.time.t_end},   {"scheme", to_string(s.time.scheme)},
               {"dt", s.time.dt},         {"tolerance", s.time.tolerance},
               {"stability", s.time.stability}, {"until", to_string(s.time.until)}, {"fsal", s.time.fsal},
               {"steady_tolerance", s.time.steady_tolerance},
               {"steady_test", s.time.steady_test == analysis::SteadyTest::section ? "section" : "means"}};
  j["prestress"] = {{"mode", to_string(s.prestress.mode)}, {"alpha", s.prestress.alpha},
                    {"controller", to_string(s.prestress.controller)},
                    {"relaxation_time", s.prestress.relaxation_time},
                    {"max_dt", s.prestress.max_dt},
                    {"max_dt_per_sqrt_ca", s.prestress.max_dt_per_sqrt_ca}};
  j["solver"] = {{"gmres_tolerance", s.solver.gmres_tolerance}, {"gmres_restart", s.solver.gmres_restart},
                 {"symmetry", to_string(s.solver.symmetry)},
                 {"preconditioner", s.solver.precondition ? "lu" : "none"},
                 {"preconditioner_refresh", s.solver.preconditioner_refresh},
                 {"gmres_max_iterations", s.solver.gmres_max_iterations}, {"hinge_penalty", s.solver.hinge_penalty},
                 {"hinge_reference", s.solver.hinge_from_rest ? "rest" : "flat"},
                 {"volume_correction", s.solver.volume_correction}, {"smoothing", s.solver.smoothing},
                 {"deflate", s.solver.deflate},
                 {"singular_radial", s.solver.singular_radial},
                 {"singular_angular", s.solver.singular_angular}};
  j["output"] = {{"frame_interval", s.output.frame_interval},
                 {"checkpoint_interval", s.output.checkpoint_interval}};
  j["monitor"] = {{"volume_drift", s.monitor.volume_drift}, {"area_drift", s.monitor.area_drift}};
  return j;
}

geometry::ReferenceShape reference_shape(const CellConfig& cell) {
  switch (cell.shape) {
    case geometry::ShapeKind::sphere: return geometry::ReferenceShape::sphere(1.0);  // the radius is the unit
    case geometry::ShapeKind::ellipsoid:
      return geometry::ReferenceShape::ellipsoid(cell.axes[0], cell.axes[1], cell.axes[2]);
    case geometry::ShapeKind::biconcave:
    case geometry::ShapeKind::biconcave_swollen:
      return geometry::ReferenceShape::erythrocyte(cell.shape, cell.length_unit);
  }
  throw std::logic_error("reference_shape: unknown shape");
}

}  // namespace vekta::config
