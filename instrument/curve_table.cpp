#include "instrument/curve_table.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "core/errors.hpp"
#include "instrument/units_conversion.hpp"

namespace vekta::instrument {

CurveRow curve_row(const CaseResult& r) {
  CurveRow row;
  row.shear_stress_Pa = r.c.shear_stress_Pa;
  row.G_s_uN_per_m = r.c.G_s_uN_per_m;
  row.capillary_number = r.c.capillary_number;
  row.viscosity_ratio = r.c.viscosity_ratio;
  row.swollen = r.c.geometry == CellGeometry::swollen ? 1.0 : 0.0;
  row.D_xy_mean = r.steady.D_xy_mean;
  row.D_xy_range = r.steady.D_xy_range;
  row.EI_diffraction = r.EI_diffraction;
  row.D_xy_p05 = r.steady.D_xy_p05;
  row.D_xy_p95 = r.steady.D_xy_p95;
  row.period_s = r.steady.period * r.c.time_unit_s;
  row.tank_treading_Hz = frequency_Hz(r.steady.tank_treading_frequency, r.c.shear_rate_per_s);
  row.converged = r.steady.converged ? 1.0 : 0.0;
  row.mesh_points = r.resolution.points;
  row.wall_seconds = r.wall_seconds;
  return row;
}

void write_curve_table(io::H5File& h5, const std::vector<CurveRow>& rows) {
  for (const CurveField& f : kCurveFields) {
    std::vector<double> column;
    column.reserve(rows.size());
    for (const CurveRow& row : rows) column.push_back(row.*f.member);
    h5.write_doubles(std::string("/curve/") + f.name, column.data(), {rows.size()});
  }
}

std::vector<CurveRow> read_curve_table(const io::H5File& h5, const std::string& path,
                                       const std::vector<std::string>& needed) {
  for (const std::string& name : needed) {
    if (std::none_of(std::begin(kCurveFields), std::end(kCurveFields),
                     [&](const CurveField& f) { return name == f.name; }))
      throw std::invalid_argument("read_curve_table: no curve field " + name);
    if (!h5.exists("/curve/" + name))
      throw InputError(path, "/curve/" + name, "", "missing from the curve table");
  }
  std::vector<CurveRow> rows;
  std::string first;  // the first column read, which sets the number of rows
  for (const CurveField& f : kCurveFields) {
    const std::string d = std::string("/curve/") + f.name;
    if (!h5.exists(d)) continue;
    const std::vector<double> column = h5.read_doubles(d);
    if (first.empty()) {
      first = d;
      rows.resize(column.size());
    } else if (column.size() != rows.size()) {
      throw InputError(path, d, std::to_string(column.size()) + " rows",
                       "differs from " + first + " (" + std::to_string(rows.size()) + " rows)");
    }
    for (size_t k = 0; k < column.size(); ++k) rows[k].*f.member = column[k];
  }
  return rows;
}

nlohmann::json curve_row_json(const CurveRow& row) {
  nlohmann::json j = nlohmann::json::object();
  for (const CurveField& f : kCurveFields) {
    const double v = row.*f.member;
    switch (f.kind) {
      case CurveFieldKind::number:
        j[f.name] = v;
        break;
      case CurveFieldKind::flag:
        j[f.name] = v != 0.0;
        break;
      case CurveFieldKind::count:
        j[f.name] = static_cast<long long>(v);
        break;
    }
  }
  return j;
}

}  // namespace vekta::instrument
