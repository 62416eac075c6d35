#pragma once
// The pictures of one case of a protocol (docs/usage.md, "vekta render": off-screen cell images for
// reports): the cell as the instrument sees it (xy) and in 3-D coloured by the largest principal
// tension, at the frame nearest the time of maximum D_xy of its averaging window.
#include <string>

namespace vekta::cli {

/// Whether this build draws (VEKTA_BUILD_RENDER): without it a protocol that asks for images is
/// refused before its cases run, not after.
#ifdef VEKTA_HAVE_RENDER
inline constexpr bool kHaveRenderer = true;
#else
inline constexpr bool kHaveRenderer = false;
#endif

/// The time of the largest /timeseries/D_xy at or after t_start (units of 1/G).
double time_of_max_D_xy(const std::string& run_file, double t_start);

struct CaseImages {
  double t = 0.0;  // the time of the frame drawn: the frame nearest the time of maximum D_xy
  std::string xy_png, three_d_png;
};

/// Draws STEM_xy.png and STEM_3d.png of `run_file` at time_of_max_D_xy(run_file, t_start), each
/// `size` (WxH) pixels. Throws InputError (exit 2) as `vekta render`, std::runtime_error when the
/// renderer cannot start, and InputError when the build has no renderer.
CaseImages render_case_images(const std::string& run_file, double t_start, const std::string& stem,
                              const std::string& size = "800x800");

}  // namespace vekta::cli
