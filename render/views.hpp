#pragma once
// The pictures of `vekta render`: one frame seen as 3-D, microscope (xy), shear plane (xz) or
// diffraction pattern, or a montage of frames.
#include <string>
#include <vector>

#include "core/names.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/results_file.hpp"
#include "render/triangulation.hpp"

namespace vekta::render {

enum class View { three_d, xy, xz, montage, diffraction };
inline constexpr auto kViewNames = names::table<View>({{View::three_d, "3d"},
                                                       {View::xy, "xy"},
                                                       {View::xz, "xz"},
                                                       {View::montage, "montage"},
                                                       {View::diffraction, "diffraction"}});
inline std::string to_string(View v) {
  return std::string(names::name_of(kViewNames, v));
}

struct ViewSettings {
  View view = View::three_d;
  View tile_view = View::xy;  // what each montage tile shows
  ColorField color = ColorField::none;
  int width = 800, height = 800;
  OrbitView orbit{};
  int samples = 24;     // parametric cells per element edge
  int supersample = 2;  // anti-aliasing: GL draws at supersample^2 times the pixels
};

/// The extent of the cell over a set of frames, so that every frame is drawn at one scale.
struct Framing {
  Bounds box;
  double radius = 1.0;  // largest distance of a vertex from box.centre()
};
Framing framing_of(const std::vector<TriangleMesh>& surfaces);

/// Half the image height (world units) of an orthographic view along `axis` (1: y, 2: z) so
/// that the cell's in-plane extent fills 70 % of the frame.
double ortho_half_height(const Framing& framing, int axis, double aspect);

/// The picture of `frames` of `run` (one frame unless the view is a montage).
Image render_picture(const RunFile& run, const std::vector<int>& frames, const ViewSettings& s);

}  // namespace vekta::render
