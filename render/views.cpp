#include "render/views.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/surface_mesh.hpp"
#include "geometry/topology.hpp"
#include "optics/fraunhofer.hpp"
#include "render/cross_section.hpp"
#include "render/diffraction.hpp"
#include "render/font.hpp"
#include "render/gl_renderer.hpp"
#include "render/overlays.hpp"

namespace vekta::render {

Framing framing_of(const std::vector<TriangleMesh>& surfaces) {
  Framing fr{bounds(surfaces.at(0).position), 0.0};
  for (const TriangleMesh& s : surfaces) fr.box.include(bounds(s.position));
  for (const TriangleMesh& s : surfaces)
    fr.radius =
        std::max(fr.radius, (s.position.colwise() - fr.box.centre()).colwise().norm().maxCoeff());
  return fr;
}

double ortho_half_height(const Framing& framing, int axis, double aspect) {
  const Eigen::Vector3d e = framing.box.extent();
  return std::max(e.x() / aspect, e(axis)) / (2.0 * 0.70);
}

namespace {

// Page colours: light backgrounds for reports, the grey of an empty bright field.
const Color kWhite{0.97, 0.97, 0.97};
const Color kInk{0.08, 0.08, 0.10};
const Color kBrightField{0.80, 0.80, 0.80};

struct Frame {
  TriangleMesh surface;
  double t;
};

struct Picture {
  std::vector<Frame> frames;
  Framing framing;
  bool colored = false;
  ValueRange range{};
  std::string field_name;
};

Picture load(const RunFile& run, const std::vector<int>& frames, const ViewSettings& s) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(run.n_elements()), run.n_b());
  Picture p;
  std::vector<TriangleMesh> surfaces;
  for (int f : frames) {
    p.frames.push_back({triangulate(mesh, run.positions(f), run.field(f, s.color), s.samples),
                        run.times()[static_cast<size_t>(f)]});
    surfaces.push_back(p.frames.back().surface);
  }
  p.framing = framing_of(surfaces);
  p.colored = s.color != ColorField::none;
  if (p.colored) {
    const auto [lo, hi] = run.field_range(frames, s.color);
    p.range = {lo, hi};
    p.field_name = s.color == ColorField::prestress ? "prestress α" : to_string(s.color);
  }
  return p;
}

Camera camera_for(View v, const Picture& p, int w, int h, const ViewSettings& s) {
  const double aspect = w / static_cast<double>(h);
  const Eigen::Vector3d c = p.framing.box.centre();
  const double reach = 2.0 * p.framing.radius;
  if (v == View::xy) return camera_xy(c, ortho_half_height(p.framing, 1, aspect), aspect, reach);
  if (v == View::xz) return camera_xz(c, ortho_half_height(p.framing, 2, aspect), aspect, reach);
  return camera_orbit(c, p.framing.radius, aspect, s.orbit);
}

SurfaceStyle style_for(View v, const Picture& p) {
  SurfaceStyle st;
  st.shading = v == View::xy ? Shading::brightfield : Shading::phong;
  st.use_colormap = p.colored;
  st.range = p.range;
  st.background_level = kBrightField.r;
  return st;
}

/// Arrows of the shear flow u = (z, 0, 0) above (+x) and below (-x) the cell, and the axes.
void draw_shear_arrows(Image& img, double width_px) {
  const int w = img.width(), h = img.height();
  std::vector<Segment2> seg;
  for (int side : {-1, 1}) {
    const double y = 0.5 * h - side * 0.40 * h;  // side +1: top (z > 0), flow towards +x
    const double x0 = 0.5 * w - side * 0.12 * w, x1 = 0.5 * w + side * 0.12 * w;
    const double head = 0.018 * w;
    seg.push_back({x0, y, x1, y});
    seg.push_back({x1, y, x1 - side * head, y - head * 0.6});
    seg.push_back({x1, y, x1 - side * head, y + head * 0.6});
  }
  draw_segments(img, seg, width_px, Color{0.35, 0.35, 0.40});
}

/// The xz view: the cross-section y = 0 outlined; without a colour map the surface is faded
/// and the section filled.
void draw_cross_section(Image& img, const Camera& cam, const TriangleMesh& surface, bool fill) {
  const int w = img.width(), h = img.height();
  if (fill)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img.at(x, y) = mix(img.at(x, y), kWhite, 0.55);
  std::vector<Segment2> seg;
  for (const auto& [a, b] : cross_section_y0(surface)) {
    const Eigen::Vector2d pa = cam.to_pixel(a, w, h), pb = cam.to_pixel(b, w, h);
    seg.push_back({pa.x(), pa.y(), pb.x(), pb.y()});
  }
  if (fill) fill_even_odd(img, seg, Color{0.62, 0.16, 0.15}, 0.80);
  draw_segments(img, seg, std::max(2.0, h / 300.0), kInk);
  draw_shear_arrows(img, std::max(2.0, h / 400.0));
}

/// One frame drawn in a w x h image.
Image draw_cell(View v, const Picture& p, const Frame& f, GlRenderer& gl, const ViewSettings& s) {
  const Camera cam = camera_for(v, p, gl.width(), gl.height(), s);
  Image img =
      composite(gl.draw(f.surface, cam, style_for(v, p)), v == View::xy ? kBrightField : kWhite);
  if (v == View::xz) draw_cross_section(img, cam, f.surface, !p.colored);
  return img;
}

double pixels_per_um(View v, const Picture& p, int w, int h, double um_per_unit) {
  return h /
         (2.0 * ortho_half_height(p.framing, v == View::xy ? 1 : 2, w / static_cast<double>(h)) *
          um_per_unit);
}

std::string time_label(const RunFile& run, double t) {
  std::string s = "G t = " + format_number(t, 4);
  if (run.capillary_number()) s += "    Ca = " + format_number(*run.capillary_number(), 3);
  return s;
}

/// Width of the right-hand panel that holds the colour bar (0 without a colour map).
int panel_width(const Picture& p, int width) {
  return p.colored ? std::max(90, width / 6) : 0;
}

void add_colorbar(Image& img, const Font& font, const Picture& p, int panel) {
  const int h = img.height();
  const Rect bar{img.width() - panel + panel / 6, h / 5, std::max(8, panel / 6), 3 * h / 5};
  draw_colorbar(img, font, p.range, p.field_name, bar, kInk);
}

Image single_view(const RunFile& run, const Picture& p, const ViewSettings& s, const Font& font) {
  const int panel = panel_width(p, s.width);
  GlRenderer gl(s.width - panel, s.height, s.supersample);
  const Image cell = draw_cell(s.view, p, p.frames.at(0), gl, s);
  Image img(s.width, s.height, s.view == View::xy ? kBrightField : kWhite);
  img.paste(cell, 0, 0);
  const int px = label_px(s.height);
  font.draw(img, px, 1.8 * px, time_label(run, p.frames[0].t), px, kInk);
  const char* caption = s.view == View::xy   ? "bright field, view along z"
                        : s.view == View::xz ? "shear plane xz, section y = 0; flow u = (z, 0, 0)"
                                             : "3-D view";
  font.draw(img, px, 3.3 * px, caption, px, kInk);
  if (s.view != View::three_d)
    draw_scale_bar(img, font, pixels_per_um(s.view, p, gl.width(), gl.height(), run.um_per_unit()),
                   kInk);
  if (p.colored) add_colorbar(img, font, p, panel);
  return img;
}

Image montage(const RunFile& run, const Picture& p, const ViewSettings& s, const Font& font) {
  const int n = static_cast<int>(p.frames.size());
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + cols - 1) / cols;
  const int panel = panel_width(p, s.width);
  const int tw = (s.width - panel) / cols, th = s.height / rows;
  GlRenderer gl(tw, th, s.supersample);
  Image img(s.width, s.height, kWhite);
  const int px = label_px(std::max(th, s.height / 3));
  for (int k = 0; k < n; ++k) {
    Image tile = draw_cell(s.tile_view, p, p.frames[static_cast<size_t>(k)], gl, s);
    font.draw(tile, 0.6 * px, 1.5 * px,
              "G t = " + format_number(p.frames[static_cast<size_t>(k)].t, 4), px, kInk);
    if (k == 0 && s.tile_view != View::three_d)
      draw_scale_bar(tile, font, pixels_per_um(s.tile_view, p, tw, th, run.um_per_unit()), kInk);
    img.paste(tile, (k % cols) * tw, (k / cols) * th);
  }
  for (int c = 1; c < cols; ++c) img.fill_rect(c * tw, 0, 1, rows * th, Color{0.6, 0.6, 0.6});
  for (int r = 1; r < rows; ++r) img.fill_rect(0, r * th, cols * tw, 1, Color{0.6, 0.6, 0.6});
  if (p.colored) add_colorbar(img, font, p, panel);
  return img;
}

/// The Fraunhofer pattern of the xy silhouette, the cell spanning 1/16 of a 1024^2 grid.
Image diffraction(const RunFile& run, const Picture& p, const ViewSettings& s, const Font& font) {
  constexpr int n = 1024;
  const Eigen::Vector3d e = p.framing.box.extent();
  const double half = 16.0 * 0.5 * std::max(e.x(), e.y());  // 2R / (2 half / n) = n / 16
  GlRenderer gl(n, n, s.supersample);
  SurfaceStyle flat;
  flat.shading = Shading::flat;
  const Raster r =
      gl.draw(p.frames.at(0).surface,
              camera_xy(p.framing.box.centre(), half, 1.0, 2.0 * p.framing.radius), flat);
  // The pixel size only labels the frequency bins, which this picture does not use: model units.
  optics::Mask mask{n, 2.0 * half / n, std::vector<double>(static_cast<size_t>(n) * n)};
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      mask.coverage[static_cast<size_t>(y) * n + static_cast<size_t>(x)] = r.alpha(x, y);
  const std::vector<double> intensity =
      optics::centred_intensity(optics::diffraction_pattern({mask}, 1));
  Image img = log_intensity_image(intensity, n, n / 2, s.width, s.height, 5.0);
  const int px = label_px(s.height);
  const Color ink{0.92, 0.92, 0.92};
  font.draw(img, px, 1.8 * px, time_label(run, p.frames[0].t), px, ink);
  font.draw(img, px, 3.3 * px, "Fraunhofer pattern of the xy silhouette, |FFT|², 5 decades (log)",
            px, ink);
  return img;
}

}  // namespace

Image render_picture(const RunFile& run, const std::vector<int>& frames, const ViewSettings& s) {
  const Font font;
  const Picture p = load(run, frames, s);
  if (s.view == View::montage) return montage(run, p, s, font);
  if (s.view == View::diffraction) return diffraction(run, p, s, font);
  return single_view(run, p, s, font);
}

}  // namespace vekta::render
