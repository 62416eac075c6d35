#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "convergence.hpp"
#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "mechanics/membrane.hpp"
#include "tolerances.hpp"

using namespace vekta::mechanics;
using namespace vekta::geometry;
using vekta::mechanics::LawKind;

namespace {

Eigen::Matrix3Xd sphere(const SurfaceMesh& mesh, double radius) {
  return place_shape(mesh, ReferenceShape::sphere(radius), Eigen::Matrix3d::Identity());
}

/// max |Δf - (2T/R) n| / (2T/R) over the nodes, and the largest tangential part relative.
struct LaplaceError {
  double total, tangential;
};

LaplaceError laplace_error(const SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                           const MembraneState& s, double T, double R) {
  const SurfaceGeometry g = compute_first_order_geometry(mesh, x);
  const double jump = 2.0 * T / R;
  LaplaceError e{0, 0};
  for (int k = 0; k < mesh.n_nodes(); ++k) {
    const Eigen::Vector3d f = s.load.col(k), n = g.n.col(k);
    e.total = std::max(e.total, (f - jump * n).norm() / jump);
    e.tangential = std::max(e.tangential, (f - f.dot(n) * n).norm() / jump);
  }
  return e;
}

}  // namespace

// docs/method.md §3: a sphere of radius R under isotropic tension T has Δf = (2T/R) n, n outward.
// Reference sphere R/(1+e) inflated to R, Skalak C = 1: T = skalak(1+e, 1+e).
TEST(MembraneLoad, InflatedSphereGivesLaplaceJump) {
  const double R = 1.5, e = 0.05;
  const MembraneLaw law(LawKind::skalak, 1.0);
  const double T = law.tensions(1.0 + e, 1.0 + e).t1;
  for (int ne : {6, 10, 14}) {
    const SurfaceMesh mesh(Topology::with_elements(ne), 12);
    const ReferenceGeometry ref(mesh, sphere(mesh, R / (1.0 + e)));
    const Eigen::Matrix3Xd x = sphere(mesh, R);
    const MembraneState s = compute_membrane_state(mesh, ref, x, law, 0.0);
    const LaplaceError err = laplace_error(mesh, x, s, T, R);
    RecordProperty("NE" + std::to_string(ne) + "_error", std::to_string(err.total));
    RecordProperty("NE" + std::to_string(ne) + "_tangential", std::to_string(err.tangential));
    std::printf("Laplace jump N_E=%d N_B=12: rel. error %.3e, tangential %.3e, stretch %.15f\n", ne,
                err.total, err.tangential, s.stretch1.maxCoeff());
    EXPECT_LT(err.total, vekta::tol::kLaplaceJumpNB12) << "N_E = " << ne;
    EXPECT_LT(err.tangential, vekta::tol::kLaplaceJumpNB12) << "N_E = " << ne;
    EXPECT_NEAR(s.stretch1.maxCoeff(), 1.0 + e, vekta::tol::kStretchNB12);
    EXPECT_NEAR(s.stretch2.minCoeff(), 1.0 + e, vekta::tol::kStretchNB12);
  }
}

// Prestress alpha on an undeformed sphere is the same load (dissertation §6.2), neo-Hookean.
TEST(MembraneLoad, PrestressedSphereGivesLaplaceJump) {
  const double R = 1.0, alpha = 0.1;
  const MembraneLaw law(LawKind::neo_hookean, 0.0);
  const double T = law.tensions(1.0 + alpha, 1.0 + alpha).t1;
  const SurfaceMesh mesh(Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd x = sphere(mesh, R);
  const ReferenceGeometry ref(mesh, x);
  const MembraneState s = compute_membrane_state(mesh, ref, x, law, alpha);
  const LaplaceError err = laplace_error(mesh, x, s, T, R);
  std::printf("Prestressed sphere N_E=10 N_B=12: rel. error %.3e, tangential %.3e\n", err.total,
              err.tangential);
  EXPECT_LT(err.total, vekta::tol::kLaplaceJumpNB12);
  EXPECT_NEAR(s.area_dilation.maxCoeff(), 1.0, vekta::tol::kRigidStretch);
  EXPECT_NEAR(s.tension_min.minCoeff(), T, vekta::tol::kRigidStretch);
}

// The Laplace-jump error decays exponentially with N_B (N_E = 6).
TEST(MembraneLoad, LaplaceJumpErrorDecaysExponentiallyWithNB) {
  const double e = 0.05;
  const MembraneLaw law(LawKind::skalak, 1.0);
  const double T = law.tensions(1.0 + e, 1.0 + e).t1;
  std::vector<double> n, err;
  for (int nb = 5; nb <= 17; nb += 2) {
    const SurfaceMesh mesh(Topology::with_elements(6), nb);
    const ReferenceGeometry ref(mesh, sphere(mesh, 1.0 / (1.0 + e)));
    const Eigen::Matrix3Xd x = sphere(mesh, 1.0);
    const MembraneState s = compute_membrane_state(mesh, ref, x, law, 0.0);
    n.push_back(nb);
    err.push_back(laplace_error(mesh, x, s, T, 1.0).total);
    std::printf("Laplace jump N_E=6 N_B=%d: %.3e\n", nb, err.back());
  }
  const double rate = vekta::testing::fitted_decay_rate(n, err, vekta::tol::kLaplaceFloor);
  RecordProperty("decades_per_NB", std::to_string(rate));
  EXPECT_GT(rate, vekta::tol::kLaplaceMinRate);
}

// A rigid motion of the reference (rotation + translation) carries no load: Δf = 0.
TEST(MembraneLoad, RigidMotionOfReferenceHasZeroLoad) {
  const SurfaceMesh mesh(Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd X =
      place_shape(mesh, ReferenceShape::ellipsoid(2.0, 1.0, 0.5), Eigen::Matrix3d::Identity());
  const ReferenceGeometry ref(mesh, X);
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd x = (Q * X).colwise() + Eigen::Vector3d(0.3, -1.0, 2.0);
  for (LawKind kind : {LawKind::skalak, LawKind::neo_hookean, LawKind::mooney_rivlin}) {
    const MembraneState s = compute_membrane_state(mesh, ref, x, MembraneLaw(kind, 0.5), 0.0);
    const double fmax = s.load.colwise().norm().maxCoeff();
    std::printf("Rigid motion, law %d: max |Δf| = %.3e, max |l-1| = %.3e\n", static_cast<int>(kind),
                fmax,
                std::max((s.stretch1.array() - 1).abs().maxCoeff(),
                         (s.stretch2.array() - 1).abs().maxCoeff()));
    EXPECT_LT(fmax, vekta::tol::kRigidLoad);
    EXPECT_NEAR(s.stretch1.maxCoeff(), 1.0, vekta::tol::kRigidStretch);
    EXPECT_NEAR(s.stretch2.minCoeff(), 1.0, vekta::tol::kRigidStretch);
  }
}

// A deformed, tensed closed membrane is in equilibrium: ∮Δf dS = 0 and ∮ x × Δf dS = 0
// (Δf = -∇s·τ with τ tangential and symmetric), to the accuracy of the discretisation.
TEST(MembraneLoad, NetForceAndTorqueOfDeformedMembraneVanish) {
  const SurfaceMesh mesh(Topology::with_elements(10), 14);
  const ReferenceGeometry ref(mesh, place_shape(mesh, ReferenceShape::ellipsoid(1.0, 0.8, 0.6),
                                                Eigen::Matrix3d::Identity()));
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3Xd x =
      place_shape(mesh, ReferenceShape::ellipsoid(1.4, 0.7, 0.65), Q);  // same material points
  const MembraneState s =
      compute_membrane_state(mesh, ref, x, MembraneLaw(LawKind::skalak, 1.0), 0.02);
  const SurfaceGeometry g = compute_first_order_geometry(mesh, x);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (int k = 0; k < mesh.n_nodes(); ++k) {
    const Eigen::Vector3d f = s.load.col(k), p = x.col(k);
    force += g.dS(k) * f;
    torque += g.dS(k) * p.cross(f);
    scale += g.dS(k) * f.norm();
  }
  std::printf("Deformed ellipsoid: |F|/∮|Δf| = %.3e, |M|/∮|Δf| = %.3e, tau in [%.3f, %.3f]\n",
              force.norm() / scale, torque.norm() / scale, s.tension_min.minCoeff(),
              s.tension_max.maxCoeff());
  EXPECT_LT(force.norm() / scale, vekta::tol::kMembraneEquilibrium);
  EXPECT_LT(torque.norm() / scale, vekta::tol::kMembraneEquilibrium);
  const TensionExtreme lo = tension_minimum(s, x), hi = tension_maximum(s, x);
  EXPECT_EQ(lo.value, s.tension_min.minCoeff());
  EXPECT_EQ(hi.value, s.tension_max.maxCoeff());
  EXPECT_EQ((hi.position - x.col(hi.node)).norm(), 0.0);
}

namespace {

/// Summed nodal force F = Σ_copies W_p √a_p Δf_p contracted with v (shape [3, N]): with the
/// weak-form load, F = -∂E/∂x of the discrete energy, the same at every copy.
double nodal_work(const SurfaceMesh& mesh, const ReferenceGeometry& ref, const Eigen::Matrix3Xd& x,
                  const Eigen::Matrix3Xd& v) {
  const MembraneState s =
      compute_membrane_state(mesh, ref, x, MembraneLaw(LawKind::skalak, 1.0), 0.0);
  const SurfaceGeometry g = compute_first_order_geometry(mesh, x);
  double w = 0.0;
  for (int k = 0; k < mesh.n_nodes(); ++k)
    w += mesh.parametric_weights()(k) * g.jacobian(k) * s.load.col(k).dot(v.col(k));
  return w;
}

}  // namespace

// The weak-form load is continuous across element edges and corners, and its linearization is
// the Hessian of the discrete elastic energy: <v, dF[w]> = <w, dF[v]> for continuous v, w. The
// per-element strong form breaks both at edges and corners (its Jacobian at rest had
// eigenvalues +2.7e3 at the cube corners for (6,8), Ca = 0.01: the corner blow-up).
TEST(MembraneLoad, WeakFormLoadIsContinuousAndItsStiffnessSymmetric) {
  const SurfaceMesh mesh(Topology::with_elements(6), 8);
  const ReferenceGeometry ref(mesh, sphere(mesh, 1.0));
  const Eigen::Matrix3Xd x =
      place_shape(mesh, ReferenceShape::ellipsoid(1.2, 0.9, 0.85), Eigen::Matrix3d::Identity());
  const MembraneState s =
      compute_membrane_state(mesh, ref, x, MembraneLaw(LawKind::skalak, 1.0), 0.0);
  EXPECT_EQ(mesh.coincident_mismatch(s.load), 0.0);
  // Continuous perturbations: smooth functions of the position.
  const Eigen::Matrix3Xd v = x.array().sin().matrix();
  const Eigen::Matrix3Xd w = (x.array() * x.array().cos()).matrix().rowwise().reverse();
  const double eps = 1e-5;  // central differences: O(eps^2) ~ 1e-10 relative
  const double vkw =
      (nodal_work(mesh, ref, x + eps * w, v) - nodal_work(mesh, ref, x - eps * w, v)) / (2 * eps);
  const double wkv =
      (nodal_work(mesh, ref, x + eps * v, w) - nodal_work(mesh, ref, x - eps * v, w)) / (2 * eps);
  std::printf("<v, dF[w]> = %.12f, <w, dF[v]> = %.12f\n", vkw, wkv);
  EXPECT_NEAR(vkw, wkv, vekta::tol::kStiffnessSymmetry * std::abs(vkw));
}

// [prestress] form = "tension": α is an isotropic tension added to the law's. On the resting
// reference sphere the load is then the Laplace jump 2α/R alone, the stretches are unscaled, and
// at α = 0 both forms give the same load bit for bit. The stretch form at the same α loads the
// sphere with the law's tension at stretch 1 + α instead.
TEST(MembraneLoad, TensionFormAddsAnIsotropicTension) {
  const double R = 1.5, alpha = 0.3;
  const MembraneLaw law(LawKind::skalak, 1.0);
  const SurfaceMesh mesh(Topology::with_elements(10), 12);
  const Eigen::Matrix3Xd x = sphere(mesh, R);
  const ReferenceGeometry ref(mesh, x);
  const MembraneState t =
      compute_membrane_state(mesh, ref, x, law, alpha, {}, {}, PrestressForm::tension);
  const LaplaceError err = laplace_error(mesh, x, t, alpha, R);
  EXPECT_LT(err.total, vekta::tol::kLaplaceJumpNB12);
  EXPECT_NEAR(t.stretch1.maxCoeff(), 1.0, vekta::tol::kStretchNB12);
  EXPECT_NEAR(t.tension_min.minCoeff(), alpha, vekta::tol::kStretchNB12);
  const MembraneState s = compute_membrane_state(mesh, ref, x, law, alpha);
  const double T = law.tensions(1.0 + alpha, 1.0 + alpha).t1;
  EXPECT_LT(laplace_error(mesh, x, s, T, R).total, vekta::tol::kLaplaceJumpNB12);
  const MembraneState t0 =
      compute_membrane_state(mesh, ref, x, law, 0.0, {}, {}, PrestressForm::tension);
  const MembraneState s0 = compute_membrane_state(mesh, ref, x, law, 0.0);
  EXPECT_EQ((t0.load - s0.load).cwiseAbs().maxCoeff(), 0.0);
}
