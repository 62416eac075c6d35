// The Duffy rules (stokes/duffy_rule.hpp): structure, the fixed-rule override, and the accuracy
// of the default sized rule against a 40 x 24 reference (duffy_harness.hpp; the full table is
// validate_duffy.cpp and docs/validation.md, "Singular quadrature").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "duffy_harness.hpp"
#include "stokes/duffy_rule.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {

/// Every line's points share its fixed coordinate, and the lines partition the rule.
void expect_lines_partition(const stokes::Rule2D& r) {
  Eigen::Index next = 0;
  for (const stokes::RuleLine& l : r.lines) {
    ASSERT_EQ(l.begin, next);
    ASSERT_GT(l.end, l.begin);
    const Eigen::VectorXd& fixed = l.eta_fixed ? r.eta : r.xi;
    for (Eigen::Index p = l.begin; p < l.end; ++p) EXPECT_EQ(fixed(p), fixed(l.begin));
    next = l.end;
  }
  EXPECT_EQ(next, r.size());
}

}  // namespace

TEST(DuffyRule, SizedRuleKeepsItsPointsOnLinesAndIntegratesTheSquare) {
  const double exact = (std::exp(0.7) - std::exp(-0.7)) / 0.7 * 2.0 * std::sin(0.4) / 0.4;
  for (const int nb : {4, 8, 12, 16}) {
    const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(6), nb);
    const Eigen::VectorXd& g = mesh.gll().nodes;
    double area_err = 0, smooth_err = 0;
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i) {
        const stokes::Rule2D r = stokes::sized_duffy_rule(g(i), g(j), nb);
        expect_lines_partition(r);
        EXPECT_TRUE((r.xi.array().abs() <= 1.0 + 1e-15).all() &&
                    (r.eta.array().abs() <= 1.0 + 1e-15).all());
        // ∫∫ 1 = 4 and ∫∫ exp(0.7 ξ) cos(0.4 η) over the square.
        area_err = std::max(area_err, std::abs(r.w.sum() / 4.0 - 1.0));
        const double f =
            (r.w.array() * (r.xi.array() * 0.7).exp() * (r.eta.array() * 0.4).cos()).sum();
        smooth_err = std::max(smooth_err, std::abs(f / exact - 1.0));
      }
    std::printf("[stokes] sized Duffy rule N_B %2d: area error %.1e, smooth integrand error %.1e\n",
                nb, area_err, smooth_err);
    EXPECT_LT(area_err, tol::kDuffyArea);
    EXPECT_LT(smooth_err, tol::kDuffyArea);
  }
}

TEST(DuffyRule, ExplicitPointCountsGiveTheFixedRule) {
  // A scene that sets singular_radial and singular_angular gets exactly the fixed rule of
  // before (10 x 6, g = 2 was the default until issue 12), so old results can be reproduced.
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(6), 6);
  stokes::BieOptions o;
  o.singular_radial = 10;
  o.singular_angular = 6;
  const stokes::QuadratureTables tables(mesh, o);
  const Eigen::VectorXd& g = mesh.gll().nodes;
  for (int c = 0; c < mesh.nodes_per_element(); ++c) {
    const stokes::Rule2D r = stokes::duffy_rule(g(c % 6), g(c / 6), 10, 6, 2.0);
    ASSERT_EQ(tables.duffy_size(c), r.size());
    EXPECT_EQ((tables.duffy_weights().segment(tables.duffy_offset(c), r.size()) - r.w)
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
    // 10 radial rings per triangle, 6 points per piece of a side (2 pieces unless the foot is a
    // corner)
    EXPECT_EQ(r.size() % 60, 0);
  }
  const stokes::QuadratureTables sized(mesh, stokes::BieOptions{});
  EXPECT_NE(sized.duffy_rows(), tables.duffy_rows());
}
