#include <gtest/gtest.h>

#include <cmath>

#include "geometry/reference_shape.hpp"
#include "instrument/diffraction.hpp"
#include "instrument/silhouette.hpp"
#include "instrument_tolerances.hpp"

using namespace vekta;

TEST(Silhouette, ConvexHullOfSquareWithInteriorPoints) {
  const auto h = instrument::convex_hull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}});
  EXPECT_EQ(h.size(), 4u);
}

// An ellipsoid with semi-axes (4, 2, 1) µm tilted 30° in the xz plane projects on xy to an
// ellipse with semi-axes sqrt(16 cos² + 1 sin²) and 2: the diffraction EI of its spectral
// silhouette must equal that ellipse's (A - B)/(A + B).
TEST(Silhouette, DiffractionOfSpectralEllipsoidSilhouetteMatchesProjectedEllipse) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd x =
      geometry::place_shape(mesh, geometry::ReferenceShape::ellipsoid(4.0, 2.0, 1.0),
                            geometry::tilt_in_shear_plane(30.0));
  const auto outline = instrument::xy_silhouette(mesh, x, 64);
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  const double A = std::sqrt(16.0 * c * c + 1.0 * s * s), B = 2.0;
  double xmax = 0, ymax = 0;
  for (const auto& v : outline) {
    xmax = std::max(xmax, std::abs(v[0]));
    ymax = std::max(ymax, std::abs(v[1]));
  }
  // The outline is the hull of samples: its error is the sampling chord sag, O((1/64)^2).
  EXPECT_NEAR(xmax, A, tol::kSilhouetteOutline);
  EXPECT_NEAR(ymax, B, tol::kSilhouetteOutline);
  const optics::Mask m = instrument::silhouette_mask(outline, 256, 0.05);
  EXPECT_NEAR(instrument::diffraction_ei({m}), (A - B) / (A + B), tol::kSilhouetteDiffractionEI);
}
