#pragma once
// Plots are drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal): vekta writes the data
// and a script into a private scratch directory and runs it.
#include <filesystem>
#include <string>

namespace vekta::cli {

/// A fresh scratch directory for one plot, unique to this process and `stem`.
std::filesystem::path plot_scratch_directory(const std::string& stem);

/// Runs gnuplot on `dir`/plot.gp, then removes `dir`; throws std::runtime_error on failure.
void run_gnuplot(const std::filesystem::path& dir);

}  // namespace vekta::cli
