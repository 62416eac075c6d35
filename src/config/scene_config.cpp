#include "config/scene_config.hpp"

#include <sstream>
#include <stdexcept>

#include "io/toml_reader.hpp"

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
  throw std::invalid_argument("expected shear or extensional");
}

std::string to_string(LawKind k) {
  switch (k) {
    case LawKind::skalak: return "skalak";
    case LawKind::neo_hookean: return "neo_hookean";
    case LawKind::mooney_rivlin: return "mooney_rivlin";
  }
  return "?";
}

std::string to_string(FlowKind k) { return k == FlowKind::shear ? "shear" : "extensional"; }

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
  r.finish();
  return f;
}

MeshConfig read_mesh(io::TableReader r) {
  MeshConfig m;
  m.elements = r.integer("elements", m.elements, 6, 14);
  if (m.elements != 6 && m.elements != 10 && m.elements != 14)
    r.fail("elements", std::to_string(m.elements), "must be 6, 10 or 14");
  m.points = r.integer("points", m.points, 4, 25);
  r.finish();
  return m;
}

TimeConfig read_time(io::TableReader r) {
  TimeConfig t;
  t.t_end = r.number("t_end", t.t_end, 0.0, 1e6);
  r.finish();
  return t;
}

SceneConfig read_scene(const toml::table& root, const std::string& label) {
  SceneConfig s;
  s.source_path = label;
  io::TableReader top(label, "", &root);
  s.cell = read_cell(io::TableReader(label, "cell", top.subtable("cell")));
  s.flow = read_flow(io::TableReader(label, "flow", top.subtable("flow")));
  s.mesh = read_mesh(io::TableReader(label, "mesh", top.subtable("mesh")));
  s.time = read_time(io::TableReader(label, "time", top.subtable("time")));
  top.finish();
  return s;
}

}  // namespace

SceneConfig parse_scene(const std::string& text, const std::string& label) {
  toml::table root;
  try {
    root = toml::parse(text, label);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "line " << e.source().begin.line << ", column " << e.source().begin.column;
    throw InputError(label, os.str(), "",
                     std::string("TOML syntax error: ") + std::string(e.description()));
  }
  SceneConfig s = read_scene(root, label);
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
               {"axes", s.cell.axes},
               {"length_unit", units::to_string(s.cell.length_unit)}};
  j["flow"] = {{"type", to_string(s.flow.type)},
               {"capillary_number", s.flow.capillary_number},
               {"viscosity_ratio", s.flow.viscosity_ratio}};
  j["mesh"] = {{"elements", s.mesh.elements}, {"points", s.mesh.points}};
  j["time"] = {{"t_end", s.time.t_end}};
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
