#include "mechanics/membrane.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/surface_geometry.hpp"

namespace vekta::mechanics {

namespace {

/// Per element and η-line, the ξ-lines of f (shape [k, N]) times D: column i becomes
/// Σ_q f_q D_qi, the transpose of mesh.d_xi (the adjoint of the spectral derivative).
Eigen::MatrixXd d_xi_adjoint(const geometry::SurfaceMesh& mesh, const Eigen::MatrixXd& f) {
  const int nb = mesh.n_b();
  Eigen::MatrixXd out(f.rows(), f.cols());
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int j = 0; j < nb; ++j) {
      const int c0 = mesh.node(e, 0, j);
      out.middleCols(c0, nb).noalias() = f.middleCols(c0, nb) * mesh.diff();
    }
  return out;
}

/// The transpose of mesh.d_eta, per element on the block seen as [k N_B, N_B].
Eigen::MatrixXd d_eta_adjoint(const geometry::SurfaceMesh& mesh, const Eigen::MatrixXd& f) {
  const int nb = mesh.n_b();
  const Eigen::Index block = f.rows() * nb;
  Eigen::MatrixXd out(f.rows(), f.cols());
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const Eigen::Index offset = static_cast<Eigen::Index>(mesh.node(e, 0, 0)) * f.rows();
    Eigen::Map<const Eigen::MatrixXd> src(f.data() + offset, block, nb);
    Eigen::Map<Eigen::MatrixXd> dst(out.data() + offset, block, nb);
    dst.noalias() = src * mesh.diff();
  }
  return out;
}

/// Δf from virtual work (docs/method.md §3 in weak form): with w_a = √a τ·t^a and the GLL
/// weights W_q, the nodal force F_p = Σ_q W_q w_a(q) ∂_a h_p(q) = -∂E/∂x_p, summed over the
/// copies of p (direct stiffness summation), divided by the summed lumped area Σ W_p √a_p.
/// For a smooth τ this equals -(1/√a) ∂_a w_a to the quadrature error; unlike the per-element
/// strong form it keeps the edge line force [τ·ν] that a tension jump across an edge exerts,
/// so the discrete elastic operator is the Hessian of the discrete energy (symmetric): the
/// strong form's missing edge term gave unstable modes at corners (Re λ = +2.7e3 at rest,
/// (6,8), Ca = 0.01; weak form: none above the flow's own +1).
Eigen::Matrix3Xd virtual_work_load(const geometry::SurfaceMesh& mesh, const Eigen::VectorXd& jac,
                                   const Eigen::Matrix3Xd& w1, const Eigen::Matrix3Xd& w2,
                                   const Eigen::MatrixXd* extra_force) {
  const Eigen::RowVectorXd weights = mesh.parametric_weights().transpose();
  Eigen::MatrixXd F = d_xi_adjoint(mesh, w1.array().rowwise() * weights.array()) +
                      d_eta_adjoint(mesh, w2.array().rowwise() * weights.array());
  if (extra_force) F += *extra_force;
  Eigen::MatrixXd area = weights.array() * jac.transpose().array();
  mesh.average_coincident(F);  // mean F / mean area = summed F / summed area
  mesh.average_coincident(area);
  Eigen::Matrix3Xd load = F;
  load.array().rowwise() /= area.row(0).array();
  return load;
}

/// out = a × b on plain arrays: Eigen's fixed-size 3-vector temporaries trip GCC 12's
/// -Warray-bounds false positive in avx512fintrin.h (GCC bug 105593) under -Werror.
void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/// The C0 interior-penalty ("hinge") force of membrane.hpp's E_h, added as ∂E_h/∂x to the
/// per-copy nodal forces F, the sign of the membrane's own F = ∂E/∂x: the load Δf is the jump
/// that balances the membrane, +∇E per area. Discretely, over the pairs of copies of each edge
/// node with weights w_ab,
///   from rest: E_h = (k/2) Σ w_ab (ψ_ab - Ψ_ab)², Ψ_ab the signed fold of the reference;
///              ∂E/∂n_a = -∂E/∂n_b = k w (ψ - Ψ) u, and through u, ∂E/∂c_a = -∂E/∂c_b =
///              k w (ψ - Ψ) (I - u u)(n_a - n_b)/|c_a - c_b|, spread evenly over each element's
///              nodes (c is their mean);
///   flat:      E_h = (k/2) Σ w_ab |n_a - n_b|², ∂E/∂n_a = -∂E/∂n_b = k w (n_a - n_b).
/// With δn = P(δt_1 × t_2 + t_1 × δt_2)/√a, P = I - n n: ∂E/∂t_1 = t_2 × q, ∂E/∂t_2 = q × t_1,
/// q = P ∂E/∂n / √a, carried to the nodes by the adjoint of the spectral derivative.
void add_hinge_force(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                     const geometry::SurfaceGeometry& g, const Eigen::Matrix3Xd& x,
                     const HingePenalty& hinge, Eigen::MatrixXd& F) {
  Eigen::Matrix3Xd dEdn = Eigen::Matrix3Xd::Zero(3, F.cols());
  if (hinge.from_rest) {
    const int per = mesh.nodes_per_element();
    const Eigen::Matrix3Xd c = element_centroids(mesh, x);
    Eigen::Matrix3Xd dEdc = Eigen::Matrix3Xd::Zero(3, mesh.n_elements());
    for (const HingePair& p : ref.hinge_pairs()) {
      const Fold f = signed_fold(g.n, c, per, p.a, p.b);
      const double s_ab = hinge.k * p.weight * (f.psi - p.rest_fold);
      dEdn.col(p.a) += s_ab * f.u;
      dEdn.col(p.b) -= s_ab * f.u;
      const Eigen::Vector3d dc = s_ab * (f.jump - f.psi * f.u) / f.separation;
      dEdc.col(p.a / per) += dc;
      dEdc.col(p.b / per) -= dc;
    }
    for (int e = 0; e < mesh.n_elements(); ++e)
      F.middleCols(e * per, per).colwise() += dEdc.col(e) / per;
  } else {
    for (const HingePair& p : ref.hinge_pairs()) {
      const double s_ab = hinge.k * p.weight;
      for (int r = 0; r < 3; ++r) {
        const double d = s_ab * (g.n(r, p.a) - g.n(r, p.b));
        dEdn(r, p.a) += d;
        dEdn(r, p.b) -= d;
      }
    }
  }
  Eigen::MatrixXd G1 = Eigen::MatrixXd::Zero(3, F.cols()), G2 = Eigen::MatrixXd::Zero(3, F.cols());
  for (Eigen::Index c = 0; c < F.cols(); ++c) {
    if (mesh.node_group()[static_cast<size_t>(c)] < 0) continue;
    const double* n = g.n.col(c).data();
    const double* d = dEdn.col(c).data();
    const double nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    double q[3];
    for (int r = 0; r < 3; ++r) q[r] = (d[r] - n[r] * nd) / g.jacobian(c);
    cross(g.t2.col(c).data(), q, G1.col(c).data());
    cross(q, g.t1.col(c).data(), G2.col(c).data());
  }
  F += d_xi_adjoint(mesh, G1) + d_eta_adjoint(mesh, G2);
}

/// The bending energy density e = 2κ (H - H_R)² J of one copy, H = ½ a^{ab} t_a·d_b with
/// d_b = ∂ñ/∂θ^b (reference_geometry.hpp, Director), and its gradient in t_1, t_2, d_1, d_2:
///   ∂e/∂d_b = s ½ t^b,  s = 4κ (H - H_R) J,
///   ∂e/∂t_c = s (½ a^{cb} d_b - ½ Σ_d (Q_cd + Q_dc) t_d) + 2κ (H - H_R)² ∂J/∂t_c,
/// Q = a^{-1} C a^{-1}, C_ab = t_a·d_b (from δa^{ab} = -a^{ac} δa_cd a^{db}), and
/// ∂J/∂t_1 = t_2 × n, ∂J/∂t_2 = n × t_1. Plain arrays (GCC bug 105593, as for cross()).
struct BendingDensity {
  double energy;
  double d_t1[3], d_t2[3], d_d1[3], d_d2[3];
};

double dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

BendingDensity bending_density(const geometry::SurfaceGeometry& g, const Director& dir,
                               Eigen::Index c, double H_ref, double kappa) {
  const double* t1 = g.t1.col(c).data();
  const double* t2 = g.t2.col(c).data();
  const double* d1 = dir.d1.col(c).data();
  const double* d2 = dir.d2.col(c).data();
  const double i11 = g.metric_inv(0, c), i12 = g.metric_inv(1, c), i22 = g.metric_inv(2, c);
  const double c11 = dot(t1, d1), c12 = dot(t1, d2), c21 = dot(t2, d1), c22 = dot(t2, d2);
  const double H = director_mean_curvature(g, dir, c);  // as the reference's H_R, bit for bit
  const double dH = H - H_ref;
  const double J = g.jacobian(c);
  const double s = 4.0 * kappa * dH * J;
  const double sJ = 2.0 * kappa * dH * dH;
  // Q = a^{-1} C a^{-1} and its symmetric part P = Q + Q^T.
  const double m11 = i11 * c11 + i12 * c21, m12 = i11 * c12 + i12 * c22;  // a^{-1} C
  const double m21 = i12 * c11 + i22 * c21, m22 = i12 * c12 + i22 * c22;
  const double q11 = m11 * i11 + m12 * i12, q12 = m11 * i12 + m12 * i22;
  const double q21 = m21 * i11 + m22 * i12, q22 = m21 * i12 + m22 * i22;
  const double p11 = 2.0 * q11, p12 = q12 + q21, p22 = 2.0 * q22;
  const double* n = g.n.col(c).data();
  double dJ1[3], dJ2[3];
  cross(t2, n, dJ1);
  cross(n, t1, dJ2);
  BendingDensity d;
  d.energy = 2.0 * kappa * dH * dH * J;
  for (int r = 0; r < 3; ++r) {
    d.d_t1[r] = s * 0.5 * (i11 * d1[r] + i12 * d2[r] - p11 * t1[r] - p12 * t2[r]) + sJ * dJ1[r];
    d.d_t2[r] = s * 0.5 * (i12 * d1[r] + i22 * d2[r] - p12 * t1[r] - p22 * t2[r]) + sJ * dJ2[r];
    d.d_d1[r] = s * 0.5 * g.tc1(r, c);
    d.d_d2[r] = s * 0.5 * g.tc2(r, c);
  }
  return d;
}

/// The bending force of membrane.hpp's E_b, ∂E_b/∂x per copy, added to F (the hinge penalty's
/// sign). Backwards through the director: g_ñ = D_ξ^T (W ∂e/∂d_1) + D_η^T (W ∂e/∂d_2) per copy,
/// summed over the node's copies (they share ñ = m/|m|, m = Σ n_c), ∂E/∂n_c = (I - ññ) Σ g_ñ / |m|
/// for each copy, then into its tangents as for the hinge penalty (δn = P(δt_1 × t_2 + t_1 ×
/// δt_2)/J), and with the direct ∂e/∂t_a into the nodes by D_ξ^T, D_η^T.
void add_bending_force(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                       const geometry::SurfaceGeometry& g, const Bending& bending,
                       Eigen::MatrixXd& F) {
  const Director dir = node_director(mesh, g);
  const Eigen::VectorXd& w = mesh.parametric_weights();
  const Eigen::Index n = F.cols();
  Eigen::MatrixXd G1(3, n), G2(3, n), Gd1(3, n), Gd2(3, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const BendingDensity d = bending_density(g, dir, c, ref.mean_curvature()(c), bending.kappa);
    for (int r = 0; r < 3; ++r) {
      G1(r, c) = w(c) * d.d_t1[r];
      G2(r, c) = w(c) * d.d_t2[r];
      Gd1(r, c) = w(c) * d.d_d1[r];
      Gd2(r, c) = w(c) * d.d_d2[r];
    }
  }
  Eigen::MatrixXd gn = d_xi_adjoint(mesh, Gd1) + d_eta_adjoint(mesh, Gd2);  // ∂E/∂ñ per copy
  for (const std::vector<int>& group : mesh.coincident_groups()) {
    double sum[3] = {0.0, 0.0, 0.0};
    for (const int c : group)
      for (int r = 0; r < 3; ++r) sum[r] += gn(r, c);
    for (const int c : group)
      for (int r = 0; r < 3; ++r) gn(r, c) = sum[r];
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    const double* nt = dir.n.col(c).data();
    const double* nc = g.n.col(c).data();
    double v[3], q[3];
    const double tn = dot(nt, gn.col(c).data());
    for (int r = 0; r < 3; ++r) v[r] = (gn(r, c) - nt[r] * tn) / dir.length(c);  // ∂E/∂n_c
    const double vn = dot(nc, v);
    for (int r = 0; r < 3; ++r) q[r] = (v[r] - nc[r] * vn) / g.jacobian(c);
    double a[3], b[3];
    cross(g.t2.col(c).data(), q, a);
    cross(q, g.t1.col(c).data(), b);
    for (int r = 0; r < 3; ++r) {
      G1(r, c) += a[r];
      G2(r, c) += b[r];
    }
  }
  F += d_xi_adjoint(mesh, G1) + d_eta_adjoint(mesh, G2);
}

}  // namespace

MembraneState compute_membrane_state(const geometry::SurfaceMesh& mesh,
                                     const ReferenceGeometry& ref, const Eigen::Matrix3Xd& x,
                                     const MembraneLaw& law, double alpha,
                                     const HingePenalty& hinge_penalty, const Bending& bending,
                                     PrestressForm form) {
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
  const bool scaled = form == PrestressForm::stretch;
  const double stretch_factor = scaled ? 1.0 + alpha : 1.0;
  const double isotropic_tension = scaled ? 0.0 : alpha;
  for (Eigen::Index k = 0; k < n; ++k) {
    PrincipalStretches ps = principal_stretches(g.t1.col(k), g.t2.col(k), ref.T1_contra().col(k),
                                                ref.T2_contra().col(k));
    s.area_dilation(k) = ps.l1 * ps.l2;
    ps.l1 *= stretch_factor;
    ps.l2 *= stretch_factor;
    PrincipalTensions tau = law.tensions(ps.l1, ps.l2);
    tau.t1 += isotropic_tension;
    tau.t2 += isotropic_tension;
    s.stretch1(k) = ps.l1;
    s.stretch2(k) = ps.l2;
    s.tension_min(k) = std::min(tau.t1, tau.t2);
    s.tension_max(k) = std::max(tau.t1, tau.t2);
    const Eigen::Matrix3d t = tension_tensor(ps, tau);
    w1.col(k) = g.jacobian(k) * (t * g.tc1.col(k));
    w2.col(k) = g.jacobian(k) * (t * g.tc2.col(k));
  }
  s.normal = g.n;
  if (hinge_penalty.k > 0.0 || bending.kappa > 0.0) {
    Eigen::MatrixXd extra = Eigen::MatrixXd::Zero(3, n);
    if (hinge_penalty.k > 0.0) add_hinge_force(mesh, ref, g, x, hinge_penalty, extra);
    if (bending.kappa > 0.0) add_bending_force(mesh, ref, g, bending, extra);
    s.load = virtual_work_load(mesh, g.jacobian, w1, w2, &extra);
  } else {
    s.load = virtual_work_load(mesh, g.jacobian, w1, w2, nullptr);
  }
  return s;
}

double hinge_energy(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                    const Eigen::Matrix3Xd& x, const HingePenalty& hinge) {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  const int per = mesh.nodes_per_element();
  const Eigen::Matrix3Xd c = element_centroids(mesh, x);
  double e = 0.0;
  for (const HingePair& p : ref.hinge_pairs()) {
    if (hinge.from_rest) {
      const double excess = signed_fold(g.n, c, per, p.a, p.b).psi - p.rest_fold;
      e += 0.5 * hinge.k * p.weight * excess * excess;
    } else {
      e += 0.5 * hinge.k * p.weight * (g.n.col(p.a) - g.n.col(p.b)).squaredNorm();
    }
  }
  return e;
}

Eigen::Matrix3Xd hinge_nodal_force(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                                   const Eigen::Matrix3Xd& x, const HingePenalty& hinge) {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(3, x.cols());
  add_hinge_force(mesh, ref, g, x, hinge, F);
  return F;
}

double bending_energy(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                      const Eigen::Matrix3Xd& x, const Bending& bending) {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  const Director dir = node_director(mesh, g);
  double e = 0.0;
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    e += mesh.parametric_weights()(c) *
         bending_density(g, dir, c, ref.mean_curvature()(c), bending.kappa).energy;
  return e;
}

Eigen::Matrix3Xd bending_nodal_force(const geometry::SurfaceMesh& mesh,
                                     const ReferenceGeometry& ref, const Eigen::Matrix3Xd& x,
                                     const Bending& bending) {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(3, x.cols());
  add_bending_force(mesh, ref, g, bending, F);
  return F;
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
