#include "mechanics/membrane.hpp"

#include <stdexcept>

#include "geometry/surface_geometry.hpp"

namespace vekta::mechanics {

MembraneState compute_membrane_state(const geometry::SurfaceMesh& mesh,
                                     const ReferenceGeometry& ref, const Eigen::Matrix3Xd& x,
                                     const MembraneLaw& law, double alpha) {
  const Eigen::Index n = x.cols();
  if (n != mesh.n_nodes() || ref.T1().cols() != n)
    throw std::invalid_argument("compute_membrane_state: x, mesh and reference disagree");
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  MembraneState s;
  s.tension_min.resize(n);
  s.tension_max.resize(n);
  s.stretch1.resize(n);
  s.stretch2.resize(n);
  s.area_dilation.resize(n);
  Eigen::Matrix3Xd w1(3, n), w2(3, n);  // √a τ·t^a, shape [3, N]
  const double prestress = 1.0 + alpha;
  for (Eigen::Index k = 0; k < n; ++k) {
    PrincipalStretches ps =
        principal_stretches(g.t1.col(k), g.t2.col(k), ref.T1_contra().col(k),
                            ref.T2_contra().col(k));
    s.area_dilation(k) = ps.l1 * ps.l2;
    ps.l1 *= prestress;
    ps.l2 *= prestress;
    const PrincipalTensions tau = law.tensions(ps.l1, ps.l2);
    s.stretch1(k) = ps.l1;
    s.stretch2(k) = ps.l2;
    s.tension_min(k) = std::min(tau.t1, tau.t2);
    s.tension_max(k) = std::max(tau.t1, tau.t2);
    const Eigen::Matrix3d t = tension_tensor(ps, tau);
    w1.col(k) = g.jacobian(k) * (t * g.tc1.col(k));
    w2.col(k) = g.jacobian(k) * (t * g.tc2.col(k));
  }
  // Δf = -(1/√a) (∂_ξ w_1 + ∂_η w_2)
  s.load = -(mesh.d_xi(w1) + mesh.d_eta(w2));
  s.load.array().rowwise() /= g.jacobian.transpose().array();
  return s;
}

namespace {

TensionExtreme extreme_at(const Eigen::VectorXd& v, Eigen::Index k, const Eigen::Matrix3Xd& x) {
  return {v(k), static_cast<int>(k), x.col(k)};
}

}  // namespace

TensionExtreme tension_minimum(const MembraneState& s, const Eigen::Matrix3Xd& x) {
  Eigen::Index k = 0;
  s.tension_min.minCoeff(&k);
  return extreme_at(s.tension_min, k, x);
}

TensionExtreme tension_maximum(const MembraneState& s, const Eigen::Matrix3Xd& x) {
  Eigen::Index k = 0;
  s.tension_max.maxCoeff(&k);
  return extreme_at(s.tension_max, k, x);
}

}  // namespace vekta::mechanics
