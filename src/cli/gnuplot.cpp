#include "cli/gnuplot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace vekta::cli {
namespace fs = std::filesystem;

fs::path plot_scratch_directory(const std::string& stem) {
  const fs::path dir =
      fs::temp_directory_path() / ("vekta_" + stem + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void run_gnuplot(const fs::path& dir) {
  const std::string cmd =
      "gnuplot '" + (dir / "plot.gp").string() + "' 2>'" + (dir / "gnuplot.err").string() + "'";
  const int rc = std::system(cmd.c_str());
  fs::remove_all(dir);
  if (rc != 0)
    throw std::runtime_error(
        "gnuplot failed (is the Debian package gnuplot-nox installed? "
        "bash scripts/setup.sh installs it)");
}

}  // namespace vekta::cli
