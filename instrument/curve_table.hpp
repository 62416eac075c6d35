#pragma once
// The curve table of a protocol run (/curve/* in the curve file, docs/results-format.md): one row
// per case, in instrument units, and one field table that the HDF5 writer, every reader and the
// JSON summary are driven from.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "instrument/protocol_run.hpp"
#include "io/h5file.hpp"

namespace vekta::instrument {

/// One case's answer. Every field is a column of doubles in the file (flags are 0 or 1).
struct CurveRow {
  double shear_stress_Pa = 0, G_s_uN_per_m = 0, capillary_number = 0, viscosity_ratio = 0;
  double swollen = 0;  // 1 for the swollen cell
  double D_xy_mean = 0, D_xy_range = 0, EI_diffraction = 0, D_xy_p05 = 0, D_xy_p95 = 0;
  double period_s = 0, tank_treading_Hz = 0;
  double converged = 0;    // the case reached its periodic state
  double mesh_points = 0;  // N_B of the case's mesh
  double wall_seconds = 0;
};

/// How a field reads in JSON: a number, a boolean (the file's 0/1), or an integer.
enum class CurveFieldKind { number, flag, count };

struct CurveField {
  const char* name;
  double CurveRow::*member;
  CurveFieldKind kind;
};

inline constexpr CurveField kCurveFields[] = {
    {"shear_stress_Pa", &CurveRow::shear_stress_Pa, CurveFieldKind::number},
    {"G_s_uN_per_m", &CurveRow::G_s_uN_per_m, CurveFieldKind::number},
    {"capillary_number", &CurveRow::capillary_number, CurveFieldKind::number},
    {"viscosity_ratio", &CurveRow::viscosity_ratio, CurveFieldKind::number},
    {"swollen", &CurveRow::swollen, CurveFieldKind::flag},
    {"D_xy_mean", &CurveRow::D_xy_mean, CurveFieldKind::number},
    {"D_xy_range", &CurveRow::D_xy_range, CurveFieldKind::number},
    {"EI_diffraction", &CurveRow::EI_diffraction, CurveFieldKind::number},
    {"D_xy_p05", &CurveRow::D_xy_p05, CurveFieldKind::number},
    {"D_xy_p95", &CurveRow::D_xy_p95, CurveFieldKind::number},
    {"period_s", &CurveRow::period_s, CurveFieldKind::number},
    {"tank_treading_Hz", &CurveRow::tank_treading_Hz, CurveFieldKind::number},
    {"converged", &CurveRow::converged, CurveFieldKind::flag},
    {"mesh_points", &CurveRow::mesh_points, CurveFieldKind::count},
    {"wall_seconds", &CurveRow::wall_seconds, CurveFieldKind::number},
};

/// The row of a case: its stress, modulus and groups, its steady state converted to seconds
/// and Hz by the case's time unit (units_conversion), its mesh and its wall time.
CurveRow curve_row(const CaseResult& r);

/// Writes /curve/NAME for every field of kCurveFields.
void write_curve_table(io::H5File& h5, const std::vector<CurveRow>& rows);

/// Reads the table of the curve file `path`. The columns in `needed` must be there (a reader
/// names what it uses; a model curve written by hand may hold only those); any other column
/// that is absent reads as 0. Throws InputError naming the file and dataset when a needed column
/// is missing or two columns differ in length.
std::vector<CurveRow> read_curve_table(const io::H5File& h5, const std::string& path,
                                       const std::vector<std::string>& needed);

/// Every field of the row by name, flags as booleans and counts as integers.
nlohmann::json curve_row_json(const CurveRow& row);

}  // namespace vekta::instrument
