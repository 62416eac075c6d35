#include "instrument/protocol_config.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "config/scene_config.hpp"
#include "core/errors.hpp"
#include "instrument/rheoscope.hpp"
#include "io/toml_reader.hpp"
#include "stokes/options.hpp"

namespace vekta::instrument {

namespace {

constexpr double kMaxViscosity_mPa_s = 1e4;
constexpr double kMaxStress_Pa = 1e3;
constexpr double kMaxG_s_uN_per_m = 1e3;

/// `geometry = "normal"` or `geometry = ["normal", "swollen"]`, distinct names.
std::vector<CellGeometry> read_geometries(const toml::node& node, const std::string& file) {
  const auto bad = [&](const std::string& problem) {
    throw InputError(file, "[cell] geometry", io::toml_value_text(node), problem);
  };
  std::vector<const toml::node*> items;
  if (const auto* arr = node.as_array()) {
    for (const toml::node& el : *arr) items.push_back(&el);
  } else {
    items.push_back(&node);
  }
  if (items.empty()) bad("expected \"normal\", \"swollen\" or a list of them");
  std::vector<CellGeometry> out;
  for (const toml::node* el : items) {
    const auto* s = el->as_string();
    if (!s) bad("expected \"normal\", \"swollen\" or a list of them");
    const std::optional<CellGeometry> g = names::find(kCellGeometryNames, s->get());
    if (!g) bad("expected " + names::allowed(kCellGeometryNames));
    out.push_back(*g);
  }
  for (const CellGeometry g : out)
    if (std::count(out.begin(), out.end(), g) > 1) bad("a geometry is listed twice");
  return out;
}

/// [cell]: `geometry` is read here; a scalar `G_s_uN_per_m` is read as a list of one.
ProtocolCellConfig read_cell(const toml::table* table, const std::string& file,
                             double medium_mPa_s) {
  ProtocolCellConfig c;
  toml::table copy = table ? *table : toml::table{};
  if (const toml::node* g = copy.get("geometry")) {
    c.geometries = read_geometries(*g, file);
    copy.erase("geometry");
  }
  if (const toml::node* gs = copy.get("G_s_uN_per_m"); gs && !gs->is_array()) {
    toml::array one;
    one.push_back(*gs);
    copy.insert_or_assign("G_s_uN_per_m", std::move(one));
  }
  io::TableReader r(file, "cell", table ? &copy : nullptr);
  if (r.has("cytoplasm_viscosity_mPa_s") && r.has("viscosity_ratio"))
    r.fail("cytoplasm_viscosity_mPa_s", io::toml_value_text(*copy.get("cytoplasm_viscosity_mPa_s")),
           "give cytoplasm_viscosity_mPa_s or viscosity_ratio, not both");
  if (r.has("cytoplasm_viscosity_mPa_s")) {
    c.cytoplasm_viscosity_mPa_s = r.positive("cytoplasm_viscosity_mPa_s", 0.0, kMaxViscosity_mPa_s);
    c.viscosity_ratio = viscosity_ratio(*c.cytoplasm_viscosity_mPa_s, medium_mPa_s);
  }
  c.viscosity_ratio = r.positive("viscosity_ratio", c.viscosity_ratio, 100.0);
  c.G_s_uN_per_m = r.numbers("G_s_uN_per_m", c.G_s_uN_per_m, 0.0, kMaxG_s_uN_per_m);
  const auto gs_text = [&] { return io::toml_value_text(*copy.get("G_s_uN_per_m")); };
  if (c.G_s_uN_per_m.empty()) r.fail("G_s_uN_per_m", gs_text(), "give at least one value");
  if (std::count(c.G_s_uN_per_m.begin(), c.G_s_uN_per_m.end(), 0.0) > 0)
    r.fail("G_s_uN_per_m", gs_text(), "every value must be > 0");
  std::vector<double> sorted = c.G_s_uN_per_m;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    r.fail("G_s_uN_per_m", gs_text(), "a value is listed twice");
  r.finish();
  return c;
}

SweepConfig read_sweep(io::TableReader r, const toml::table* table) {
  SweepConfig s;
  s.shear_stress_Pa = r.numbers("shear_stress_Pa", s.shear_stress_Pa, 0.0, kMaxStress_Pa);
  const std::vector<double>& v = s.shear_stress_Pa;
  const auto text = [&] { return io::toml_value_text(*table->get("shear_stress_Pa")); };
  if (v.empty()) r.fail("shear_stress_Pa", text(), "give at least one stress");
  if (v.front() <= 0.0) r.fail("shear_stress_Pa", text(), "every stress must be > 0");
  for (std::size_t k = 1; k < v.size(); ++k)
    if (v[k] <= v[k - 1]) r.fail("shear_stress_Pa", text(), "must be strictly ascending");
  s.chains = r.integer("chains", s.chains, 1, static_cast<int>(v.size()));
  r.finish();
  return s;
}

AccuracyConfig read_accuracy(io::TableReader r) {
  AccuracyConfig a;
  a.D_xy_abs_tol = r.positive("D_xy_abs_tol", a.D_xy_abs_tol, 0.1);
  a.max_points = r.integer("max_points", a.max_points, 4, stokes::kMaxPoints);
  a.points = r.integer("points", a.points, std::numeric_limits<int>::min(),
                       std::numeric_limits<int>::max());
  if (a.points != 0 && (a.points < 4 || a.points > stokes::kMaxPoints))
    r.fail("points", r.value_text("points"),
           "expected 0 (the resolution rule's mesh) or an N_B in [4, " +
               std::to_string(stokes::kMaxPoints) + "]");
  a.time_scheme = r.choice("time_scheme", a.time_scheme, kCaseTimeSchemeNames);
  if (r.has("hinge_penalty"))
    a.hinge_penalty = r.number("hinge_penalty", 0.0, 0.0, config::kMaxHingePenalty);
  r.finish();
  return a;
}

RheoscopeConfig read_rheoscope(io::TableReader r, const ProtocolCellConfig& cell) {
  RheoscopeConfig c;
  c.cells = r.integer("cells", c.cells, 1, 1000000);
  c.seed = r.integer("seed", c.seed, 0, 2147483647);
  c.G_s_cv = r.number("G_s_cv", c.G_s_cv, 0.0, 2.0);
  c.swollen_fraction = r.number("swollen_fraction", c.swollen_fraction, 0.0, 1.0);
  c.G_s_nodes = r.integer("G_s_nodes", c.G_s_nodes, 1, 50);
  if (c.G_s_cv > 0.0 && cell.G_s_uN_per_m.size() != 1) {
    std::ostringstream cv;
    cv << c.G_s_cv;
    r.fail("G_s_cv", cv.str(),
           "a G_s population needs exactly one (mean) value in [cell] G_s_uN_per_m");
  }
  const auto has = [&](CellGeometry g) {
    return std::find(cell.geometries.begin(), cell.geometries.end(), g) != cell.geometries.end();
  };
  std::ostringstream v;
  v << c.swollen_fraction;
  if (c.swollen_fraction > 0.0 && !has(CellGeometry::swollen))
    r.fail("swollen_fraction", v.str(), "needs \"swollen\" in [cell] geometry");
  if (c.swollen_fraction < 1.0 && !has(CellGeometry::normal))
    r.fail("swollen_fraction", v.str(), "below 1 needs \"normal\" in [cell] geometry");
  r.finish();
  return c;
}

ModelConfig read_model(io::TableReader r) {
  ModelConfig m;
  m.length_unit = r.choice("length_unit", m.length_unit, units::kErythrocyteLengthNames);
  m.C = r.positive("C", m.C, 1e6);
  m.prestress_form = r.choice("prestress_form", m.prestress_form, config::kPrestressFormNames);
  r.finish();
  return m;
}

ProtocolOutputConfig read_output(io::TableReader r) {
  ProtocolOutputConfig o;
  o.images = r.boolean("images", o.images);
  r.finish();
  return o;
}

void read_protocol_table(io::TableReader r, ProtocolConfig& p) {
  p.name = r.string("name", std::filesystem::path(p.source_path).stem().string());
  p.instrument = r.choice("instrument", p.instrument, kInstrumentNames);
  r.finish();
}

ProtocolConfig read_protocol(const toml::table& root, const std::string& label) {
  ProtocolConfig p;
  p.source_path = label;
  io::TableReader top(label, "", &root);
  read_protocol_table(io::TableReader(label, "protocol", top.subtable("protocol")), p);
  io::TableReader medium(label, "medium", top.subtable("medium"));
  p.medium.viscosity_mPa_s =
      medium.positive("viscosity_mPa_s", p.medium.viscosity_mPa_s, kMaxViscosity_mPa_s);
  medium.finish();
  p.cell = read_cell(top.subtable("cell"), label, p.medium.viscosity_mPa_s);
  const toml::table* sweep = top.subtable("sweep");
  p.sweep = read_sweep(io::TableReader(label, "sweep", sweep), sweep);
  p.accuracy = read_accuracy(io::TableReader(label, "accuracy", top.subtable("accuracy")));
  const toml::table* rheo = top.subtable("rheoscope");
  if (p.instrument == InstrumentKind::rheoscope) {
    p.rheoscope = read_rheoscope(io::TableReader(label, "rheoscope", rheo), p.cell);
  } else if (rheo) {
    top.fail("rheoscope", "", "only for instrument = \"rheoscope\"");
  }
  p.model = read_model(io::TableReader(label, "model", top.subtable("model")));
  p.output = read_output(io::TableReader(label, "output", top.subtable("output")));
  top.finish();
  return p;
}

}  // namespace

ProtocolConfig parse_protocol(const std::string& text, const std::string& label) {
  ProtocolConfig p = read_protocol(io::parse_toml_text(text, label), label);
  p.text = text;
  return p;
}

ProtocolConfig load_protocol(const std::string& path) {
  std::string text;
  const toml::table root = io::parse_toml_file(path, &text);
  ProtocolConfig p = read_protocol(root, path);
  p.text = text;
  return p;
}

std::vector<double> simulated_G_s(const ProtocolConfig& protocol) {
  const auto& r = protocol.rheoscope;
  if (!r || r->G_s_cv == 0.0) return protocol.cell.G_s_uN_per_m;
  return lognormal_nodes(protocol.cell.G_s_uN_per_m.front(), r->G_s_cv, r->G_s_nodes);
}

std::vector<Case> expand_cases(const ProtocolConfig& protocol) {
  std::vector<Case> cases;
  for (const CellGeometry geometry : protocol.cell.geometries) {
    for (const double gs : simulated_G_s(protocol)) {
      for (const double sigma : protocol.sweep.shear_stress_Pa) {
        PhysicalCase phys{
            sigma,    protocol.medium.viscosity_mPa_s, protocol.cell.viscosity_ratio, gs,
            geometry, protocol.model.length_unit};
        const DimensionlessCase d = to_dimensionless(phys);
        cases.push_back(Case{static_cast<int>(cases.size()), sigma, gs, geometry,
                             d.capillary_number, d.viscosity_ratio, d.shear_rate_per_s,
                             d.time_unit_s, d.length_unit_um});
      }
    }
  }
  return cases;
}

}  // namespace vekta::instrument
