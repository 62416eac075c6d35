#pragma once
// Off-screen OpenGL drawing of a triangulated surface with OSMesa (Mesa's software
// rasteriser: no display, no GPU). GL 2.1 compatibility profile with GLSL 1.20 shaders.
#include <memory>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"
#include "render/render_error.hpp"
#include "render/triangulation.hpp"

namespace vekta::render {

enum class Shading {
  phong,        // Blinn-Phong per fragment, key and fill light (the 3-D view)
  brightfield,  // transmitted light, darker where the surface is steep (the microscope view)
  flat,         // unlit: the colour map or the base colour exactly (silhouettes, tests)
};

struct SurfaceStyle {
  Shading shading = Shading::phong;
  bool use_colormap = false;  // colour by TriangleMesh::value through viridis over `range`
  ValueRange range{};
  Color base{0.78, 0.22, 0.20};    // surface colour without a colour map
  double background_level = 0.80;  // brightfield: the grey of the empty field
};

/// Premultiplied RGBA of the drawn surface over transparent black, top row first,
/// shape [height, width, 4]; alpha is the pixel's coverage (from supersampling).
struct Raster {
  int width = 0, height = 0;
  std::vector<double> rgba;
  double alpha(int x, int y) const { return rgba[offset(x, y) + 3]; }
  size_t offset(int x, int y) const {
    return 4 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
  }
};

/// `raster` over `background`.
Image composite(const Raster& raster, const Color& background);

class GlRenderer {
 public:
  /// An OSMesa context of width*supersample x height*supersample pixels; throws RenderError.
  GlRenderer(int width, int height, int supersample);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  Raster draw(const TriangleMesh& tri, const Camera& camera, const SurfaceStyle& style);

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
  int width_, height_, ss_;
};

}  // namespace vekta::render
