#pragma once
// Measured elongation-index curves (docs/usage.md, "vekta fit"): `#` comment lines (the source), a
// header row `shear_stress_Pa,EI[,EI_sd]` (`EI_err` is accepted for the SD column), then rows.
#include <optional>
#include <string>
#include <vector>

namespace vekta::instrument {

struct CurvePoint {
  double shear_stress_Pa = 0.0;
  double EI = 0.0;
  std::optional<double> EI_sd;  // present for every point or for none
  int line = 0;                 // 1-based line of the file, for messages
};

struct MeasuredCurve {
  std::string source_path;                 // the file (or label) it came from
  std::vector<std::string> comment_lines;  // the `#` header lines, verbatim (without '#')
  std::string sd_column;                   // "EI_sd", "EI_err" or "" (no SD column)
  std::vector<CurvePoint> points;          // in file order
  bool has_sd() const { return !sd_column.empty(); }
};

/// Reads and checks a curve. Throws InputError naming the file, "line N, column C" and the
/// value for: an empty file, a missing or unknown column, a wrong field count, a non-numeric
/// value, a stress <= 0, an SD <= 0, |EI| >= 1, or a stress that repeats an earlier one.
MeasuredCurve read_curve_csv(const std::string& path);
/// Same, from text; `label` stands for the file name in messages.
MeasuredCurve parse_curve_csv(const std::string& text, const std::string& label);

}  // namespace vekta::instrument
