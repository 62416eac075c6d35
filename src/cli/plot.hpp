#pragma once
#include <string>

namespace vekta::cli {

struct PlotOptions {
  std::string curve_path;   // curve file written by `vekta protocol`
  std::string data_path;    // optional measured CSV: points with error bars and a fitted curve
  std::string output_path = "curve.png";
  double stress_min_Pa = 0.0, stress_max_Pa = 1e300;  // the points fitted (all are drawn)
  int width = 1000, height = 700;
};

/// `vekta plot`: the EI-against-shear-stress curve on a log stress axis, drawn by gnuplot
/// (Debian's gnuplot-nox, pngcairo terminal): a well-kept plotting program rather than a
/// hand-written plotting library; vekta writes the data and the script and runs it.
int run_plot_command(const PlotOptions& opt);

}  // namespace vekta::cli
