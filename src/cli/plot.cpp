#include "cli/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cli/gnuplot.hpp"
#include "cli/model_curve.hpp"
#include "core/errors.hpp"
#include "instrument/curve_csv.hpp"
#include "instrument/curve_table.hpp"
#include "instrument/lorca_parameters.hpp"
#include "instrument/protocol_config.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {
namespace fs = std::filesystem;
namespace {

/// Columns of the simulated curve: stress, D_xy mean, 5th and 95th percentiles, EI (diffraction).
void write_model_table(const std::string& curve, const fs::path& out) {
  const io::H5File h5(curve, io::H5File::Mode::read_only);
  if (!h5.exists("/curve/shear_stress_Pa"))
    throw InputError(curve, "/curve", "", "not a curve file written by vekta protocol");
  const std::vector<instrument::CurveRow> rows = instrument::read_curve_table(
      h5, curve,
      {"shear_stress_Pa", "D_xy_mean", "D_xy_p05", "D_xy_p95", "EI_diffraction", "converged"});
  std::ofstream f(out);
  for (const instrument::CurveRow& r : rows)
    if (r.converged != 0.0)
      f << r.shear_stress_Pa << " " << r.D_xy_mean << " " << r.D_xy_p05 << " " << r.D_xy_p95 << " "
        << r.EI_diffraction << "\n";
}

/// Measured points, and the model at the fitted G_s on a fine log grid of stresses.
std::string write_data_and_fit(const PlotOptions& opt, const fs::path& dir) {
  const instrument::MeasuredCurve data = instrument::read_curve_csv(opt.data_path);
  std::ofstream pts(dir / "data.txt");
  for (const auto& p : data.points)
    pts << p.shear_stress_Pa << " " << p.EI << " " << p.EI_sd.value_or(0.0) << "\n";
  const ModelFromFile model = read_model_curve(opt.curve_paths.front());
  // Every point is drawn; those in the window are fitted.
  const instrument::MeasuredCurve fitted =
      fitting_window(data, opt.stress_min_Pa, opt.stress_max_Pa, opt.data_path);
  const instrument::FitResult fit =
      instrument::fit_shear_modulus(fitted, model.curve, model.length_um);
  std::ofstream fc(dir / "fit.txt");
  for (int k = 0; k <= 200; ++k) {
    const double ca =
        model.curve.Ca_min() * std::pow(model.curve.Ca_max() / model.curve.Ca_min(), k / 200.0);
    fc << ca * fit.G_s_uN_per_m / model.length_um << " " << model.curve(ca)
       << "\n";  // σ = Ca G_s / l
  }
  char label[160];
  std::snprintf(label, sizeof label, "fit: G_s = %.3g uN/m [%.3g, %.3g]", fit.G_s_uN_per_m,
                fit.ci_low_uN_per_m, fit.ci_high_uN_per_m);
  return label;
}

/// The non-linear Lineweaver-Burk fit of every measured point, on a fine log grid of stresses
/// from half the lowest to twice the highest; returns its key title.
std::string write_lineweaver_burk(const PlotOptions& opt, const fs::path& dir) {
  const instrument::MeasuredCurve data = instrument::read_curve_csv(opt.data_path);
  const instrument::LineweaverBurkFit lb = instrument::fit_lorca_parameters(data).nonlinear;
  const auto [lo, hi] = std::minmax_element(
      data.points.begin(), data.points.end(),
      [](const auto& a, const auto& b) { return a.shear_stress_Pa < b.shear_stress_Pa; });
  const double s0 = 0.5 * lo->shear_stress_Pa, s1 = 2.0 * hi->shear_stress_Pa;
  std::ofstream f(dir / "lb.txt");
  for (int k = 0; k <= 200; ++k) {
    const double s = s0 * std::pow(s1 / s0, k / 200.0);
    f << s << " " << instrument::lineweaver_burk_EI(s, lb.EI_max.value, lb.SS_half_Pa.value)
      << "\n";
  }
  char label[160];
  std::snprintf(label, sizeof label,
                "Lineweaver-Burk fit of the data: EI_{max} = %.3g, SS_{1/2} = %.3g Pa",
                lb.EI_max.value, lb.SS_half_Pa.value);
  return label;
}

/// Whether a file of `vekta protocol` holds rheoscope readings; InputError when it is no HDF5 file.
bool is_rheoscope_file(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path, "curve", path, "no such file");
  std::unique_ptr<io::H5File> h5;
  try {
    h5 = std::make_unique<io::H5File>(path, io::H5File::Mode::read_only);
  } catch (const std::runtime_error&) {
    throw InputError(path, "curve", path,
                     "not an HDF5 file (a curve file written by vekta protocol)");
  }
  return h5->exists("/rheoscope/shear_stress_Pa");
}

/// A text for a single-quoted gnuplot string ('' is a literal ').
std::string gnuplot_quoted(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out;
}

/// One data file per population and stress: the histogram as a closed step outline of the
/// probability density, counts / (cells x bin width). Returns the plot clause of each.
std::vector<std::string> write_rheoscope_tables(const std::vector<std::string>& paths,
                                                const fs::path& dir) {
  static const char* const colours[] = {"#08519c", "#e6550d", "#31a354",
                                        "#756bb1", "#636363", "#d6616b"};
  std::vector<std::string> clauses;
  for (const std::string& path : paths) {
    const io::H5File h5(path, io::H5File::Mode::read_only);
    const instrument::ProtocolConfig p =
        instrument::parse_protocol(h5.read_string("/protocol/text"), path);
    const instrument::RheoscopeConfig population =
        p.rheoscope.value_or(instrument::RheoscopeConfig{});
    const auto stress = h5.read_doubles("/rheoscope/shear_stress_Pa"),
               mean = h5.read_doubles("/rheoscope/D_xy_mean");
    const auto sd = h5.read_doubles("/rheoscope/D_xy_sd"),
               cells = h5.read_doubles("/rheoscope/cells");
    const auto p025 = h5.read_doubles("/rheoscope/D_xy_p025"),
               p975 = h5.read_doubles("/rheoscope/D_xy_p975");
    if (stress.empty())
      throw InputError(path, "/rheoscope", "",
                       "no population: no stress has all its cases complete");
    const auto converged = h5.exists("/rheoscope/converged")
                               ? h5.read_doubles("/rheoscope/converged")
                               : std::vector<double>(stress.size(), 1.0);
    for (size_t k = 0; k < stress.size(); ++k) {
      char group[48];
      std::snprintf(group, sizeof group, "/rheoscope/stress_%03zu/", k);
      const auto edges = h5.read_doubles(std::string(group) + "bin_edges");
      const auto counts = h5.read_doubles(std::string(group) + "counts");
      const fs::path table = dir / ("rheoscope_" + std::to_string(clauses.size()) + ".txt");
      std::ofstream f(table);
      f << edges.front() << " 0\n";
      for (size_t b = 0; b < counts.size(); ++b)
        f << edges[b] << " " << counts[b] / (cells[k] * (edges[b + 1] - edges[b])) << "\n";
      f << edges.back() << " 0\n";
      char title[320];
      std::snprintf(
          title, sizeof title,
          "%s, %.3g Pa (G_s cv %.3g, swollen %.3g): D_xy %.3f +- %.3f (SD), 95 %% [%.3f, %.3f], "
          "width %.3f%s",
          p.name.c_str(), stress[k], population.G_s_cv, population.swollen_fraction, mean[k], sd[k],
          p025[k], p975[k], p975[k] - p025[k], converged[k] != 0.0 ? "" : " (NOT CONVERGED)");
      const char* colour = colours[clauses.size() % (sizeof colours / sizeof *colours)];
      std::ostringstream clause;  // (not chained std::string +: GCC 12's -Wrestrict false positive)
      clause << "'" << table.string() << "' using 1:2 with steps lw 2 lc rgb '" << colour
             << "' title '" << gnuplot_quoted(title) << "'";
      clauses.push_back(clause.str());
    }
  }
  return clauses;
}

}  // namespace

int plot_rheoscope_distributions(const PlotOptions& opt) {
  if (!opt.data_path.empty())
    throw InputError(
        opt.curve_paths.front(), "--data", opt.data_path,
        "a measured EI curve goes with an ektacytometer curve file, not with rheoscope files");
  const fs::path dir = plot_scratch_directory("plot");
  const std::vector<std::string> clauses = write_rheoscope_tables(opt.curve_paths, dir);
  std::ofstream gp(dir / "plot.gp");
  gp << "set terminal pngcairo noenhanced size " << opt.width << "," << opt.height
     << " font 'DejaVu Sans,11'\n"
     << "set output '" << fs::absolute(opt.output_path).string() << "'\n"
     << "set xlabel 'D_xy of the silhouette ellipse'\nset ylabel 'probability density'\n"
     << "set title 'Rheoscope: D_xy of cells seen once each, at random phases of their "
        "oscillation'\n"
     // x margins, so that the outer steps do not fall on the border; room above for the key
     << "set key top left Left reverse font ',9'\nset grid\nset yrange [0:*]\n"
     << "set offsets graph 0.03, graph 0.03, graph 0.35, 0\n"
     << "plot ";
  for (size_t k = 0; k < clauses.size(); ++k) gp << (k ? ", \\\n     " : "") << clauses[k];
  gp << "\n";
  gp.close();
  run_gnuplot(dir);
  return kExitOk;
}

int run_plot_command(const PlotOptions& opt) {
  if (opt.curve_paths.empty()) throw InputError("vekta plot", "curve", "", "give a curve file");
  size_t rheoscope = 0;
  for (const std::string& path : opt.curve_paths)
    if (is_rheoscope_file(path)) ++rheoscope;
  if (rheoscope == opt.curve_paths.size()) return plot_rheoscope_distributions(opt);
  if (rheoscope > 0)
    throw InputError(opt.curve_paths.front(), "curve", "",
                     "rheoscope files and ektacytometer curves cannot share a plot");
  if (opt.curve_paths.size() > 1)
    throw InputError(
        opt.curve_paths[1], "curve", opt.curve_paths[1],
        "one ektacytometer curve per plot (several files: rheoscope populations only)");
  return plot_ei_curve(opt);
}

int plot_ei_curve(const PlotOptions& opt) {
  const std::string& curve_path = opt.curve_paths.front();
  const fs::path dir = plot_scratch_directory("plot");
  write_model_table(curve_path, dir / "model.txt");
  std::string fit_label, lb_label;
  if (!opt.data_path.empty()) {
    fit_label = write_data_and_fit(opt, dir);
    lb_label = write_lineweaver_burk(opt, dir);
  }
  std::ofstream gp(dir / "plot.gp");
  gp << "set terminal pngcairo size " << opt.width << "," << opt.height
     << " font 'DejaVu Sans,12'\n"
     << "set output '" << fs::absolute(opt.output_path).string() << "'\n"
     << "set logscale x\nset xlabel 'wall shear stress (Pa)'\nset ylabel 'elongation index'\n"
     << "set key right bottom\nset grid\n"
     << "plot '" << (dir / "model.txt").string()
     << "' using 1:3:4 with filledcurves lc rgb '#c6dbef' title 'D_{xy} 5-95 %', \\\n"
     // The diffraction EI often lies on D_xy: its small filled squares go under D_xy's large open
     // circles, so that both stay visible.
     << "     '' using 1:5 with linespoints lw 1 pt 5 ps 0.9 lc rgb '#2ca25f' title 'EI, simulated "
        "diffraction', \\\n"
     << "     '' using 1:2 with linespoints lw 2 pt 6 ps 1.8 lc rgb '#08519c' title 'D_{xy} time "
        "average'";
  if (!fit_label.empty())
    gp << ", \\\n     '" << (dir / "lb.txt").string()
       << "' using 1:2 with lines lw 1.5 dt 3 lc rgb '#756bb1' title '" << lb_label << "'"
       << ", \\\n     '" << (dir / "fit.txt").string()
       << "' using 1:2 with lines lw 2 dt 2 lc rgb '#e6550d' title '" << fit_label
       << "', \\\n     '" << (dir / "data.txt").string()
       << "' using 1:2:3 with yerrorbars pt 9 ps 1.3 lc rgb 'black' title 'measured'";
  gp << "\n";
  gp.close();
  run_gnuplot(dir);
  return kExitOk;
}

}  // namespace vekta::cli
