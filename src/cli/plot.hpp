#pragma once
#include <string>
#include <vector>

namespace vekta::cli {

struct PlotOptions {
  /// Files written by `vekta protocol`: one ektacytometer curve, or one or more rheoscope files
  /// (their D_xy distributions side by side).
  std::vector<std::string> curve_paths;
  std::string data_path;  // optional measured CSV: points with error bars and a fitted curve
  std::string output_path = "curve.png";
  double stress_min_Pa = 0.0, stress_max_Pa = 1e300;  // the points fitted (all are drawn)
  int width = 1000, height = 700;
};

/// `vekta plot`: the EI-against-shear-stress curve on a log stress axis or, for rheoscope files,
/// the D_xy histogram of each population and stress as a probability density (so that
/// populations of different sizes compare), drawn by gnuplot (Debian's gnuplot-nox, pngcairo
/// terminal): a well-kept plotting program rather than a hand-written plotting library; vekta
/// writes the data and the script and runs it. Mixing the two kinds, several ektacytometer
/// curves, or `--data` with rheoscope files is an input error (exit 2).
int run_plot_command(const PlotOptions& opt);

/// The two drawings of run_plot_command, for a caller that knows which one it wants (a
/// rheoscope protocol's file has both an EI curve and distributions): the EI curve of
/// curve_paths.front(), and the D_xy distributions of every file in curve_paths.
int plot_ei_curve(const PlotOptions& opt);
int plot_rheoscope_distributions(const PlotOptions& opt);

}  // namespace vekta::cli
