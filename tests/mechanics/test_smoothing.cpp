#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "convergence.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "mechanics/membrane.hpp"
#include "spectral/lagrange.hpp"
#include "tolerances.hpp"

using namespace vekta::mechanics;
using namespace vekta::geometry;
using vekta::mechanics::LawKind;

namespace {

/// Eq. 3.10 in closed form: the polynomial with values f at the Jacobi points xj, endpoint
/// values f(±1) and endpoint derivatives f'(±1), evaluated at y.
double eq_3_10(const Eigen::VectorXd& xj, const Eigen::VectorXd& f_j, double fm, double fp,
               double dfm, double dfp, double y) {
  const Eigen::Index nj = xj.size();
  double b_minus = 1.0, b_plus = 1.0;  // eq. 3.11
  for (Eigen::Index j = 0; j < nj; ++j) {
    b_minus += 1.0 / (1.0 + xj(j));
    b_plus += 1.0 / (1.0 - xj(j));
  }
  double pi_minus = 1.0, pi_plus = 1.0, interior = 0.0;
  for (Eigen::Index j = 0; j < nj; ++j) {
    pi_minus *= (y - xj(j)) / (-1.0 - xj(j));
    pi_plus *= (y - xj(j)) / (1.0 - xj(j));
    double li = 1.0;
    for (Eigen::Index m = 0; m < nj; ++m)
      if (m != j) li *= (y - xj(m)) / (xj(j) - xj(m));
    interior += li * f_j(j) / std::pow(xj(j) * xj(j) - 1.0, 2);
  }
  const double qm = (y - 1.0) * (y - 1.0) / 4.0, qp = (y + 1.0) * (y + 1.0) / 4.0;
  return std::pow(y * y - 1.0, 2) * interior + pi_minus * qm * (y + 1.0) * dfm +
         pi_plus * qp * (y - 1.0) * dfp + pi_minus * qm * (1.0 + b_minus * (y + 1.0)) * fm +
         pi_plus * qp * (1.0 - b_plus * (y - 1.0)) * fp;
}

/// Gegenbauer C_n^{(5/2)}(x) ∝ P_n^{(2,2)}(x), by the three-term recurrence.
double gegenbauer52(int n, double x) {
  const double lam = 2.5;
  double c0 = 1.0, c1 = 2.0 * lam * x;
  if (n == 0) return c0;
  for (int k = 2; k <= n; ++k) {
    const double c2 = (2.0 * x * (k + lam - 1.0) * c1 - (k + 2.0 * lam - 2.0) * c0) / k;
    c0 = c1;
    c1 = c2;
  }
  return c1;
}

/// Material points of the sphere mapped onto the ellipsoid (a, b, c), rotated by Q.
Eigen::Matrix3Xd ellipsoid(const SurfaceMesh& mesh, double a, double b, double c,
                           const Eigen::Matrix3d& Q = Eigen::Matrix3d::Identity()) {
  return place_shape(mesh, ReferenceShape::ellipsoid(a, b, c), Q);
}

/// Adds δ v_e (1 + ξ/2 + η²/3) on each element e (v_e a fixed pseudo-random unit vector):
/// jumps of order δ in position and in first derivatives at every element edge.
Eigen::Matrix3Xd seed_mismatch(const SurfaceMesh& mesh, Eigen::Matrix3Xd x, double delta) {
  const Eigen::VectorXd& z = mesh.gll().nodes;
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const Eigen::Vector3d v =
        Eigen::Vector3d(std::sin(1.0 + 3.1 * e), std::cos(2.0 + 1.7 * e), std::sin(0.5 * e - 1.0))
            .normalized();
    for (int j = 0; j < mesh.n_b(); ++j)
      for (int i = 0; i < mesh.n_b(); ++i)
        x.col(mesh.node(e, i, j)) += delta * (1.0 + z(i) / 2.0 + z(j) * z(j) / 3.0) * v;
  }
  return x;
}

double max_abs(const Eigen::MatrixXd& m) {
  return m.cwiseAbs().maxCoeff();
}

/// Largest normal difference over coincident groups of 3 or more nodes (element corners).
double corner_normal_mismatch(const SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  const Eigen::Matrix3Xd n = compute_first_order_geometry(mesh, x).n;
  double worst = 0.0;
  for (const auto& g : mesh.coincident_groups())
    if (g.size() > 2)
      for (size_t a = 1; a < g.size(); ++a)
        worst = std::max(worst, (n.col(g[a]) - n.col(g[0])).norm());
  return worst;
}

}  // namespace

// Gauss-Jacobi points with weight (1-x²)²: zeros of P_n^{(2,2)} ∝ C_n^{(5/2)}.
TEST(HermiteLine, JacobiPointsAreZerosOfP22) {
  const Eigen::VectorXd x2 = gauss_jacobi_nodes(2, 2.0);
  EXPECT_NEAR(x2(1), 1.0 / std::sqrt(7.0), vekta::tol::kJacobiTwoPoint);
  EXPECT_NEAR(x2(0), -1.0 / std::sqrt(7.0), vekta::tol::kJacobiTwoPoint);
  double worst = 0.0;
  for (int n = 1; n <= 21; ++n) {
    const Eigen::VectorXd x = gauss_jacobi_nodes(n, 2.0);
    const double scale = gegenbauer52(n, 1.0);  // max of |C_n| on [-1, 1]
    for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(gegenbauer52(n, x(k))) / scale);
  }
  std::printf("Jacobi (2,2) zeros: max |C_n^(5/2)(x_k)| / C_n(1) = %.3e\n", worst);
  EXPECT_LT(worst, vekta::tol::kJacobiZeros);
}

// The operator built by collocation is eq. 3.10-3.11 in closed form, and reproduces every
// polynomial of degree N_B - 1 given its true endpoint derivatives.
TEST(HermiteLine, MatchesEq310AndReproducesPolynomials) {
  for (int nb : {4, 6, 12, 20, 25}) {
    const Eigen::VectorXd z = vekta::spectral::gauss_lobatto_legendre(nb).nodes;
    const HermiteLine h = hermite_line(z);
    const vekta::spectral::LagrangeBasis basis(z);
    const Eigen::MatrixXd J = basis.interpolation_matrix(h.jacobi_points);
    const Eigen::MatrixXd D = basis.differentiation_matrix();
    double closed_form = 0.0, reproduce = 0.0;
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd f = Eigen::VectorXd::Random(nb);
      const Eigen::VectorXd df = D * f;
      const Eigen::VectorXd p = h.values * f + h.d_minus * df(0) + h.d_plus * df(nb - 1);
      reproduce = std::max(reproduce, (p - f).cwiseAbs().maxCoeff());
      // Arbitrary endpoint derivatives: compare with the closed form at the GLL nodes.
      const double dm = 3.0 * trial - 1.0, dp = 0.5 - trial;
      const Eigen::VectorXd q = h.values * f + h.d_minus * dm + h.d_plus * dp;
      const Eigen::VectorXd fj = J * f;
      for (int k = 0; k < nb; ++k)
        closed_form =
            std::max(closed_form,
                     std::abs(q(k) - eq_3_10(h.jacobi_points, fj, f(0), f(nb - 1), dm, dp, z(k))));
    }
    std::printf(
        "N_B=%2d: |collocation - eq.3.10| = %.2e, polynomial reproduction %.2e, "
        "Lebesgue-like norm %.2f\n",
        nb, closed_form, reproduce, h.values.cwiseAbs().rowwise().sum().maxCoeff());
    EXPECT_LT(closed_form, vekta::tol::kHermiteOperator) << "N_B = " << nb;
    EXPECT_LT(reproduce, vekta::tol::kHermiteOperator) << "N_B = " << nb;
  }
}

// With compatible endpoint data (the derivatives of one tensor-product polynomial g, whose
// mixed derivatives agree at the corners), the two passes impose every edge derivative exactly,
// whatever the values f (edge values are kept); and f = g is reproduced.
TEST(HermitePasses, ImposeCompatibleEdgeDerivativesExactly) {
  const SurfaceMesh mesh(Topology::with_elements(10), 12);
  const Smoother smoother(mesh);
  const int nb = mesh.n_b();
  const Eigen::MatrixXd g = Eigen::MatrixXd::Random(3, mesh.n_nodes());
  const Eigen::MatrixXd gx = mesh.d_xi(g), ge = mesh.d_eta(g);
  Eigen::MatrixXd f = Eigen::MatrixXd::Random(3, mesh.n_nodes());
  smoother.hermite_passes(f, gx, ge);
  const Eigen::MatrixXd fx = mesh.d_xi(f), fe = mesh.d_eta(f);
  double err = 0.0;
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int m = 0; m < nb; ++m)
      for (int end : {0, nb - 1}) {
        const int a = mesh.node(e, end, m), b = mesh.node(e, m, end);
        err = std::max({err, (fx.col(a) - gx.col(a)).cwiseAbs().maxCoeff(),
                        (fe.col(b) - ge.col(b)).cwiseAbs().maxCoeff()});
      }
  Eigen::MatrixXd h = g;
  smoother.hermite_passes(h, gx, ge);
  std::printf("Compatible data: edge derivative error %.2e, reproduction of g %.2e\n", err,
              max_abs(h - g));
  EXPECT_LT(err / max_abs(gx), vekta::tol::kHermitePasses);
  EXPECT_LT(max_abs(h - g), vekta::tol::kHermitePasses);
}

// A smooth (analytic) shape: smoothing changes it only at the level of the spectral
// truncation error (which decays exponentially with N_B), keeps positions continuous to
// round-off, makes normals at element corners continuous to round-off, reduces the edge
// normal mismatch, and a second application changes less than the first.
TEST(SmoothGeometry, SmoothShapeChangesOnlyAtTruncationLevel) {
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int ne : {6, 10, 14}) {
    std::vector<double> n, change;
    for (int nb : {8, 10, 12, 14, 16}) {
      const SurfaceMesh mesh(Topology::with_elements(ne), nb);
      const Smoother smoother(mesh);
      const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 1.0, 1.0));
      const Eigen::Matrix3Xd x0 = ellipsoid(mesh, 1.3, 0.9, 0.8, Q);
      Eigen::Matrix3Xd x = x0;
      smoother.smooth_geometry(ref, x);
      Eigen::Matrix3Xd x2 = x;
      smoother.smooth_geometry(ref, x2);
      n.push_back(nb);
      change.push_back(max_abs(x - x0));
      const double nm0 = normal_mismatch(mesh, x0), nm1 = normal_mismatch(mesh, x);
      std::printf(
          "N_E=%2d N_B=%2d: change %.2e, second change %.2e, normal mismatch %.2e -> "
          "%.2e (corners %.2e), position mismatch %.2e\n",
          ne, nb, change.back(), max_abs(x2 - x), nm0, nm1, corner_normal_mismatch(mesh, x),
          mesh.coincident_mismatch(x));
      EXPECT_LT(mesh.coincident_mismatch(x), vekta::tol::kSmoothedPosition);
      EXPECT_LT(corner_normal_mismatch(mesh, x), vekta::tol::kSmoothedCornerNormal);
      EXPECT_LT(nm1, nm0 / vekta::tol::kSmoothNormalReduction);
      EXPECT_LT(max_abs(x2 - x), change.back() / vekta::tol::kSmoothSecondChangeRatio);
      if (nb == 12) {
        EXPECT_LT(change.back(), vekta::tol::kSmoothChangeNB12);
      }
    }
    const double rate = vekta::testing::fitted_decay_rate(n, change);
    std::printf("N_E=%2d: change decays by %.2f decades per N_B\n", ne, rate);
    EXPECT_GT(rate, vekta::tol::kSmoothChangeRate);
  }
}

// Frame indifference: smoothing commutes with rigid motions (A -> Q A, eqs. 3.8-3.9 linear).
TEST(SmoothGeometry, CommutesWithRigidMotion) {
  const SurfaceMesh mesh(Topology::with_elements(14), 10);
  const Smoother smoother(mesh);
  const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 0.9, 0.7));
  const Eigen::Matrix3Xd x0 = seed_mismatch(mesh, ellipsoid(mesh, 1.3, 0.9, 0.8), 1e-3);
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.3).normalized()).toRotationMatrix();
  const Eigen::Vector3d c(0.5, -2.0, 1.0);
  Eigen::Matrix3Xd a = x0, b = (Q * x0).colwise() + c;
  smoother.smooth_geometry(ref, a);
  smoother.smooth_geometry(ref, b);
  const Eigen::Matrix3Xd qa = (Q * a).colwise() + c;
  std::printf("Rigid motion commutes: %.2e\n", max_abs(b - qa));
  EXPECT_LT(max_abs(b - qa), vekta::tol::kSmoothedPosition * 10.0);
}

// A seeded O(δ) mismatch of positions and first derivatives at every element edge: positions
// become continuous to round-off and normals at element corners continuous to round-off.
TEST(SmoothGeometry, SeededMismatchPositionsAndCornersBecomeContinuous) {
  for (int ne : {6, 10, 14}) {
    const SurfaceMesh mesh(Topology::with_elements(ne), 12);
    const Smoother smoother(mesh);
    const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 1.0, 1.0));
    const Eigen::Matrix3Xd x0 = ellipsoid(mesh, 1.3, 0.9, 0.8);
    const Eigen::Matrix3Xd seeded = seed_mismatch(mesh, x0, 1e-3);
    Eigen::Matrix3Xd averaged = seeded, x = seeded;
    mesh.average_coincident(averaged);
    smoother.smooth_geometry(ref, x);
    std::printf(
        "Seeded N_E=%2d: position mismatch %.2e -> %.2e; corner normals %.2e -> %.2e; "
        "edge normals %.2e (0-order only %.2e) -> %.2e; distance to shape %.2e\n",
        ne, mesh.coincident_mismatch(seeded), mesh.coincident_mismatch(x),
        corner_normal_mismatch(mesh, seeded), corner_normal_mismatch(mesh, x),
        normal_mismatch(mesh, seeded), normal_mismatch(mesh, averaged), normal_mismatch(mesh, x),
        max_abs(x - x0));
    EXPECT_LT(mesh.coincident_mismatch(x), vekta::tol::kSmoothedPosition);
    EXPECT_LT(corner_normal_mismatch(mesh, x), vekta::tol::kSmoothedCornerNormal);
  }
}

// Not asserted: that the edge normals of a seeded shape become continuous. They do not. The two
// sequential 1-D passes of eq. 3.10 leave an O(δ) normal mismatch along edges that are ξ-edges
// of an element (the η-pass re-interpolates the imposed ∂x/∂ξ line with the corner twist
// ∂_ξ(∂x/∂η)|target, which is not compatible with ∂_η(∂x/∂ξ)|target): at N_E = 6, N_B = 12,
// δ = 1e-3 it went 2.5e-3 -> 8.3e-3. This is one reason the smoothing is off by default. The
// edge kinks it was meant to remove are held down by the hinge penalty instead
// (tests/mechanics/test_hinge_penalty.cpp, docs/validation.md §E).

// Load smoothing (eqs. 3.12-3.13): a constant load is unchanged to round-off; the membrane
// load of a smooth deformed capsule changes only at its truncation level; a seeded load
// mismatch becomes continuous to round-off.
TEST(SmoothLoad, ConstantAndSmoothLoadsAreKept) {
  for (int ne : {6, 10, 14}) {
    const SurfaceMesh mesh(Topology::with_elements(ne), 12);
    const Smoother smoother(mesh);
    const ReferenceGeometry ref(mesh, ellipsoid(mesh, 1.0, 1.0, 1.0));
    const Eigen::Matrix3Xd x = ellipsoid(mesh, 1.2, 0.95, 0.9);
    Eigen::Matrix3Xd constant = Eigen::Vector3d(0.3, -1.0, 2.0).replicate(1, mesh.n_nodes());
    const Eigen::Matrix3Xd constant0 = constant;
    smoother.smooth_load(x, constant);
    const MembraneState s =
        compute_membrane_state(mesh, ref, x, MembraneLaw(LawKind::skalak, 1.0), 0.0);
    Eigen::Matrix3Xd load = s.load;
    smoother.smooth_load(x, load);
    const double scale = max_abs(s.load);
    Eigen::Matrix3Xd seeded = seed_mismatch(mesh, s.load, 1e-3 * scale);
    smoother.smooth_load(x, seeded);
    std::printf(
        "Load N_E=%2d: constant %.2e; smooth load change %.2e (relative, load mismatch "
        "%.2e); seeded: continuity %.2e\n",
        ne, max_abs(constant - constant0), max_abs(load - s.load) / scale,
        mesh.coincident_mismatch(s.load) / scale, mesh.coincident_mismatch(seeded) / scale);
    EXPECT_LT(max_abs(constant - constant0), vekta::tol::kSmoothedPosition * 10.0);
    EXPECT_LT(max_abs(load - s.load) / scale, vekta::tol::kSmoothLoadChangeNB12);
    EXPECT_LT(mesh.coincident_mismatch(seeded) / scale, vekta::tol::kSmoothedPosition);
  }
}
