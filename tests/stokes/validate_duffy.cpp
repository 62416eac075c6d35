// The singular-quadrature accuracy table of docs/validation.md ("Singular quadrature"): single-
// and double-layer pair errors (duffy_harness.hpp) against N_B for the fixed rules and the
// default sized rule, on the tilted ellipsoid and erythrocyte at N_E = 10. Slow (~minutes).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "duffy_harness.hpp"

using namespace vekta;

namespace {

struct Shape {
  const char* name;
  Eigen::Matrix3Xd (*place)(const geometry::SurfaceMesh&);
};

Eigen::Matrix3Xd ellipsoid(const geometry::SurfaceMesh& m) {
  return stokes_test::ellipsoid_nodes(m, geometry::tilt_in_shear_plane(20.0));
}
Eigen::Matrix3Xd erythrocyte(const geometry::SurfaceMesh& m) {
  return geometry::place_shape(m,
                               geometry::ReferenceShape::erythrocyte(geometry::ShapeKind::biconcave,
                                                                     units::ErythrocyteLength::R0),
                               geometry::tilt_in_shear_plane(20.0));
}

struct Rule {
  const char* name;
  int radial, angular, far_order;  // radial = angular = 0: the default sized rule
};

}  // namespace

// Asserted: the sized rule's self and near errors fall with N_B (N_B = 14 at least 50x below
// N_B = 6; measured self 530x / 3150x, near 147x / 95x on the ellipsoid / erythrocyte, whose near
// error stalls at 2e-7..4e-7 from N_B = 10) and, from N_B = 10 on, its self error lies below the
// fixed 10 x 6 rule's. VEKTA_DUFFY_NB=n runs one N_B.
TEST(SingularQuadrature, PairErrorsAgainstNB) {
  const char* only = std::getenv("VEKTA_DUFFY_NB");
  for (const Shape& shape : {Shape{"ellipsoid", ellipsoid}, Shape{"erythrocyte", erythrocyte}}) {
    std::vector<double> sized_self, sized_near;
    for (int nb = 6; nb <= 14; nb += 2) {
      if (only && std::atoi(only) != nb) continue;
      const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10), nb);
      const Eigen::Matrix3Xd x = shape.place(mesh);
      const stokes::QuadratureTables ref(mesh, stokes_test::reference_rule_options());
      std::vector<int> elements;
      for (int e = 0; e < mesh.n_elements(); ++e) elements.push_back(e);
      double fixed_self = 0;
      for (const Rule& r :
           {Rule{"10x6", 10, 6, 0}, Rule{"20x12", 20, 12, 0}, Rule{"sized", 0, 0, 0},
            Rule{"sized far+4", 0, 0, nb + 4}, Rule{"sized far+8", 0, 0, nb + 8}}) {
        stokes::BieOptions o;
        o.singular_radial = r.radial;
        o.singular_angular = r.angular;
        o.far_order = r.far_order;
        const stokes::QuadratureTables tables(mesh, o);
        const stokes_test::PairErrors e = stokes_test::pair_errors(tables, ref, x, elements);
        std::printf(
            "%-11s N_B %2d %-12s pts/centre %6.1f | S self %.1e (interior c %.1e) near %.1e far "
            "%.1e | "
            "D near %.1e far %.1e all %.1e\n",
            shape.name, nb, r.name, stokes_test::points_per_centre(tables), e.self, e.self_interior,
            e.near, e.far, e.d_near, e.d_far, e.d_all);
        std::fflush(stdout);
        if (r.radial == 10) fixed_self = e.self;
        if (r.radial == 0 && r.far_order == 0) {
          sized_self.push_back(e.self);
          sized_near.push_back(e.near);
          if (nb >= 10) {
            EXPECT_LT(e.self, fixed_self) << shape.name << " N_B " << nb;
          }
        }
      }
    }
    if (sized_self.size() == 5) {
      EXPECT_LT(sized_self.back(), sized_self.front() / 50.0) << shape.name;
      EXPECT_LT(sized_near.back(), sized_near.front() / 50.0) << shape.name;
    }
  }
}
