// Pictures measured as images: silhouette areas and axes, colours, edge samples.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/reference_shape.hpp"
#include "render/colormap.hpp"
#include "render/font.hpp"
#include "render/gl_renderer.hpp"
#include "render/overlays.hpp"
#include "render/render_error.hpp"
#include "render/triangulation.hpp"
#include "render_tolerances.hpp"

namespace vr = vekta::render;
namespace vg = vekta::geometry;

namespace {

constexpr int kPx = 400;       // image side
constexpr double kHalf = 1.6;  // half the image side, world units
constexpr double kPxPerUnit = kPx / (2.0 * kHalf);

vr::TriangleMesh surface(const vg::ReferenceShape& shape, const Eigen::VectorXd& field = {},
                         int m = 24) {
  const vg::SurfaceMesh mesh(vg::Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd x = vg::place_shape(mesh, shape, Eigen::Matrix3d::Identity());
  return vr::triangulate(mesh, x, field, m);
}

vr::Raster draw_xy(const vr::TriangleMesh& tri, const vr::SurfaceStyle& style) {
  vr::GlRenderer gl(kPx, kPx, 2);
  return gl.draw(tri, vr::camera_xy(Eigen::Vector3d::Zero(), kHalf, 1.0, 3.0), style);
}

vr::SurfaceStyle flat() {
  vr::SurfaceStyle s;
  s.shading = vr::Shading::flat;
  return s;
}

/// Zeroth and second central moments of the coverage mask: area, var x, var y (pixels).
struct Moments {
  double area, var_x, var_y;
};
Moments moments(const vr::Raster& r) {
  double m0 = 0, mx = 0, my = 0, mxx = 0, myy = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const double a = r.alpha(x, y), px = x + 0.5, py = y + 0.5;
      m0 += a, mx += a * px, my += a * py, mxx += a * px * px, myy += a * py * py;
    }
  mx /= m0, my /= m0;
  return {m0, mxx / m0 - mx * mx, myy / m0 - my * my};
}

}  // namespace

TEST(Silhouette, SphereAreaIsPiRSquared) {
  const vr::Raster r = draw_xy(surface(vg::ReferenceShape::sphere(1.0)), flat());
  const double r_px = 1.0 * kPxPerUnit;
  EXPECT_NEAR(moments(r).area / (std::numbers::pi * r_px * r_px), 1.0,
              vekta::tol::render::kSilhouetteArea);
}

TEST(Silhouette, EllipsoidMomentsGiveItsSemiAxes) {
  // A uniform ellipse of semi-axes a, b has <x^2> = a^2/4 and <y^2> = b^2/4.
  const double a = 1.4, b = 0.9, c = 0.5;
  const vr::Raster r = draw_xy(surface(vg::ReferenceShape::ellipsoid(a, b, c)), flat());
  const Moments m = moments(r);
  EXPECT_NEAR(2.0 * std::sqrt(m.var_x) / (a * kPxPerUnit), 1.0,
              vekta::tol::render::kSilhouetteAxes);
  EXPECT_NEAR(2.0 * std::sqrt(m.var_y) / (b * kPxPerUnit), 1.0,
              vekta::tol::render::kSilhouetteAxes);
  EXPECT_NEAR(m.area / (std::numbers::pi * a * b * kPxPerUnit * kPxPerUnit), 1.0,
              vekta::tol::render::kSilhouetteArea);
}

TEST(Triangulation, SharedEdgeSamplesCoincideAndNormalsPointOutward) {
  const vg::ReferenceShape rbc = vg::ReferenceShape::erythrocyte(
      vg::ShapeKind::biconcave, vekta::units::ErythrocyteLength::R0);
  const vr::TriangleMesh tri = surface(rbc, {}, 8);
  EXPECT_LT(vr::edge_sample_mismatch(tri, 10, 8), vekta::tol::render::kEdgeMismatch);
  const vr::TriangleMesh sphere = surface(vg::ReferenceShape::sphere(1.0), {}, 8);
  const Eigen::VectorXd radial = (sphere.normal.array() * sphere.position.array()).colwise().sum();
  EXPECT_GT(radial.minCoeff(), 0.999);  // n = x on the unit sphere
}

TEST(ColorMap, FieldExtremaMapToTheColourBarEnds) {
  // Field f = z on the unit sphere over [-1, 1]: the pole facing the camera (+z) is the maximum.
  const vg::SurfaceMesh mesh(vg::Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd x =
      vg::place_shape(mesh, vg::ReferenceShape::sphere(1.0), Eigen::Matrix3d::Identity());
  vr::SurfaceStyle s = flat();
  s.use_colormap = true;
  s.range = {-1.0, 1.0};
  vr::Image bar(200, 400, vr::Color{1, 1, 1});
  const vr::Font font;
  const vr::Rect where{20, 50, 20, 300};
  vr::draw_colorbar(bar, font, s.range, "f", where, vr::Color{});
  for (double sign : {1.0, -1.0}) {
    const Eigen::VectorXd f = sign * x.row(2).transpose();
    const vr::Image img = vr::composite(draw_xy(vr::triangulate(mesh, x, f, 24), s), vr::Color{});
    const vr::Color centre = img.at(kPx / 2, kPx / 2);
    const vr::Color end =
        sign > 0 ? bar.at(where.x + 10, where.y) : bar.at(where.x + 10, where.y + where.h - 1);
    const vr::Color expected = vr::viridis(sign > 0 ? 1.0 : 0.0);
    for (const vr::Color& c : {centre, end}) {
      EXPECT_NEAR(c.r, expected.r, vekta::tol::render::kColorChannel);
      EXPECT_NEAR(c.g, expected.g, vekta::tol::render::kColorChannel);
      EXPECT_NEAR(c.b, expected.b, vekta::tol::render::kColorChannel);
    }
  }
}

TEST(ColorMap, ViridisEndsAreTheTableEnds) {
  EXPECT_NEAR(vr::viridis(0.0).r, 0.267004, vekta::tol::render::kViridisTableEnd);
  EXPECT_NEAR(vr::viridis(1.0).g, 0.906157, vekta::tol::render::kViridisTableEnd);
  EXPECT_NEAR(vr::viridis(2.0).b, vr::viridis(1.0).b, vekta::tol::render::kViridisClamp);
}

TEST(Offscreen, ContextThatCannotStartThrowsRenderError) {
  try {
    vr::GlRenderer gl(0, 0, 1);
    FAIL() << "an empty off-screen buffer was accepted";
  } catch (const vr::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("OSMesa"), std::string::npos) << e.what();
  }
}

TEST(Offscreen, MissingFontFileIsNamed) {
  try {
    const vr::Font font("/nonexistent/vekta.ttf");
    FAIL() << "a missing font was accepted";
  } catch (const vr::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/vekta.ttf"), std::string::npos);
  }
}

TEST(ScaleBar, NiceLengthsAreOneTwoFive) {
  EXPECT_DOUBLE_EQ(vr::nice_length(2.3), 2.0);
  EXPECT_DOUBLE_EQ(vr::nice_length(7.0), 5.0);
  EXPECT_DOUBLE_EQ(vr::nice_length(0.99), 0.5);
  EXPECT_DOUBLE_EQ(vr::nice_length(10.0), 10.0);
}
