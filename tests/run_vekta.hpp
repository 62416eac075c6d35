#pragma once
// Runs the real `vekta` binary (VEKTA_BINARY) as a user would, capturing exit code and output.
#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vekta::testing {

struct RunResult {
  int code;
  std::string out, err;
};

/// The whole text of the file at `path` ("" if it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `vekta ARGS` with stdout/stderr captured in files under `dir` and no standard input;
/// `launcher` (e.g. an mpirun command line) goes before the binary.
inline RunResult run_vekta(const std::string& args, const std::filesystem::path& dir,
                           const std::string& launcher = "") {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int st = std::system((launcher + std::string(VEKTA_BINARY) + " " + args + " >" +
                              out.string() + " 2>" + err.string() + " </dev/null")
                                 .c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, read_text(out), read_text(err)};
}

/// Whether `path` starts with the PNG signature and holds more than `min_bytes` (a plot with
/// axes and text, not an empty canvas).
inline bool is_png_picture(const std::filesystem::path& path, std::uintmax_t min_bytes = 10000) {
  std::ifstream png(path, std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  return png && std::string(sig + 1, 3) == "PNG" && std::filesystem::file_size(path) > min_bytes;
}

}  // namespace vekta::testing
