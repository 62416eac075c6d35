#pragma once
// `vekta report CURVE.h5 [--data CSV] -o report.html`: one self-contained HTML file (pictures
// embedded, nothing fetched at view time) with the protocol, the model's settings and
// assumptions, the mesh and wall time of each case, the EI curve with the data and the fit,
// the cell at each stress, the G_s fit table and EI_max and SS½ of data and model.
#include <string>

namespace vekta::cli {

struct ReportOptions {
  std::string curve_path;   // curve file of vekta protocol (its cases beside it)
  std::string data_path;    // optional measured CSV: the G_s fit and its tables
  std::string output_path;  // the HTML file
  double stress_min_Pa = 0.0, stress_max_Pa = 1e300;  // the G_s fit's window (as vekta fit)
  int image_px = 440;                                 // side of each cell picture
  bool quiet = false;
};

/// Writes the report; returns the exit code (InputError for a bad curve file, CSV or window).
int run_report_command(const ReportOptions& opt);

}  // namespace vekta::cli
