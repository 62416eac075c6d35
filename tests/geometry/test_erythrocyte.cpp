#include <gtest/gtest.h>

#include <cmath>

#include "analysis/shape_diagnostics.hpp"
#include "convergence.hpp"
#include "geometry/integrals.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "tolerances.hpp"

using namespace vekta;
using namespace vekta::geometry;

namespace {

struct AreaVolume {
  double area_um2, volume_um3;
};

AreaVolume spectral_area_volume(ShapeKind kind, int ne, int nb) {
  const SurfaceMesh mesh(Topology::with_elements(ne), nb);
  const ReferenceShape shape = ReferenceShape::erythrocyte(kind, units::ErythrocyteLength::R0);
  const Eigen::Matrix3Xd x = place_shape(mesh, shape, tilt_in_shear_plane(20.0));
  const analysis::ShapeDiagnostics d = analysis::shape_diagnostics(mesh, x);
  const double u = shape.scales().unit_um;
  return {d.area * u * u, d.volume * u * u * u};
}

}  // namespace

// docs/validation.md §A, from independent 1-D quadrature (printed to 7 and 6 significant digits).
TEST(EvansFung, OneDimensionalQuadratureMatchesPublishedValues) {
  const EvansFung n = EvansFung::normal(), s = EvansFung::swollen();
  EXPECT_NEAR(n.area_um2(), 134.0897, tol::kPrintedDigits4);
  EXPECT_NEAR(n.volume_um3(), 94.0911, tol::kPrintedDigits4);
  EXPECT_NEAR(n.a_eq_um(), 2.82154, tol::kPrintedDigits5);
  EXPECT_NEAR(s.area_um2(), 133.884, tol::kPrintedDigits3);
  EXPECT_NEAR(s.volume_um3(), 116.565, tol::kPrintedDigits3);
}

TEST(EvansFung, SpectralAreaAndVolumeMatchAtTenElementsTwelvePoints) {
  for (ShapeKind kind : {ShapeKind::biconcave, ShapeKind::biconcave_swollen}) {
    const EvansFung ef = kind == ShapeKind::biconcave ? EvansFung::normal() : EvansFung::swollen();
    const AreaVolume av = spectral_area_volume(kind, 10, 12);
    const double e_area = std::abs(av.area_um2 / ef.area_um2() - 1.0);
    const double e_vol = std::abs(av.volume_um3 / ef.volume_um3() - 1.0);
    std::printf("%s: relative area error %.2e, volume error %.2e at N_E=10, N_B=12\n",
                to_string(kind).c_str(), e_area, e_vol);
    EXPECT_LT(e_area, tol::kErythrocyteRelative);
    EXPECT_LT(e_vol, tol::kErythrocyteRelative);
  }
}

TEST(EvansFung, AreaErrorDecaysExponentiallyWithNB) {
  const EvansFung ef = EvansFung::normal();
  std::vector<double> n, e_area, e_vol;
  for (int nb = 5; nb <= 13; ++nb) {
    const AreaVolume av = spectral_area_volume(ShapeKind::biconcave, 10, nb);
    n.push_back(nb);
    e_area.push_back(std::abs(av.area_um2 / ef.area_um2() - 1.0));
    e_vol.push_back(std::abs(av.volume_um3 / ef.volume_um3() - 1.0));
  }
  const double ra = vekta::testing::fitted_decay_rate(n, e_area, 1e-12);
  const double rv = vekta::testing::fitted_decay_rate(n, e_vol, 1e-12);
  std::printf(
      "normal cell, N_E=10: area error %.2e -> %.2e (rate %.3f decades/N_B), volume "
      "rate %.3f\n",
      e_area.front(), e_area.back(), ra, rv);
  EXPECT_GT(ra, 0.4);
  EXPECT_GT(rv, 0.4);
}

TEST(EvansFung, EquivalentRadiusAndReducedVolume) {
  const EvansFung n = EvansFung::normal();
  const double v_sphere = 4.0 / 3.0 * M_PI * std::pow(n.area_um2() / (4.0 * M_PI), 1.5);
  EXPECT_NEAR(n.volume_um3() / v_sphere, 0.644, tol::kPrintedDigits3);  // 94.09 µm³ in 134.09 µm²
}
