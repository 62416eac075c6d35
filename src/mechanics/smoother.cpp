#include "mechanics/smoother.hpp"

#include "geometry/surface_geometry.hpp"

namespace vekta::mechanics {

namespace {

/// A = t_a ⊗ T^a per node, column-major 3x3 in each column, shape [9, N] (dissertation eq. 3.8).
Eigen::MatrixXd strain_field(const Eigen::MatrixXd& t1, const Eigen::MatrixXd& t2,
                             const ReferenceGeometry& ref) {
  Eigen::MatrixXd A(9, t1.cols());
  for (Eigen::Index k = 0; k < t1.cols(); ++k) {
    Eigen::Map<Eigen::Matrix3d> a(A.col(k).data());
    a = t1.col(k) * ref.T1_contra().col(k).transpose() +
        t2.col(k) * ref.T2_contra().col(k).transpose();
  }
  return A;
}

/// ∇s f = t^a ⊗ ∂_a f per node, entry (i, j) = t^a_i ∂_a f_j, shape [9, N] (eq. 3.12).
Eigen::MatrixXd gradient_field(const geometry::SurfaceGeometry& g, const Eigen::MatrixXd& f1,
                               const Eigen::MatrixXd& f2) {
  Eigen::MatrixXd G(9, f1.cols());
  for (Eigen::Index k = 0; k < f1.cols(); ++k) {
    Eigen::Map<Eigen::Matrix3d> m(G.col(k).data());
    m = g.tc1.col(k) * f1.col(k).transpose() + g.tc2.col(k) * f2.col(k).transpose();
  }
  return G;
}

/// out_k = M_k v_k (transpose: M_kᵀ v_k) for the 3x3 tensors M of shape [9, N], v [3, N].
Eigen::MatrixXd apply_tensor(const Eigen::MatrixXd& M, const Eigen::MatrixXd& v, bool transpose) {
  Eigen::MatrixXd out(3, v.cols());
  for (Eigen::Index k = 0; k < v.cols(); ++k) {
    Eigen::Map<const Eigen::Matrix3d> m(M.col(k).data());
    if (transpose)
      out.col(k).noalias() = m.transpose() * v.col(k);
    else
      out.col(k).noalias() = m * v.col(k);
  }
  return out;
}

}  // namespace

Smoother::Smoother(const geometry::SurfaceMesh& mesh)
    : mesh_(mesh), line_(hermite_line(mesh.gll().nodes)) {}

void Smoother::xi_pass(Eigen::MatrixXd& f, const Eigen::MatrixXd& df_dxi) const {
  // Per element and η-line j: the block [k, N_B] (columns i) -> block valuesᵀ + f'(±1) d_±ᵀ.
  const int nb = mesh_.n_b();
  const Eigen::MatrixXd vt = line_.values.transpose();
  Eigen::MatrixXd line(f.rows(), nb);
  for (int e = 0; e < mesh_.n_elements(); ++e)
    for (int j = 0; j < nb; ++j) {
      const int c0 = mesh_.node(e, 0, j);
      line.noalias() = f.middleCols(c0, nb) * vt;
      line.noalias() += df_dxi.col(c0) * line_.d_minus.transpose();
      line.noalias() += df_dxi.col(c0 + nb - 1) * line_.d_plus.transpose();
      f.middleCols(c0, nb) = line;
    }
}

void Smoother::eta_pass(Eigen::MatrixXd& f, const Eigen::MatrixXd& df_deta) const {
  // Per element, the block seen as [k N_B, N_B] (row r + k i, column j), as in d_eta.
  const int nb = mesh_.n_b();
  const Eigen::Index k = f.rows();
  const Eigen::Index rows = k * nb;
  const Eigen::MatrixXd vt = line_.values.transpose();
  Eigen::MatrixXd block(rows, nb);
  for (int e = 0; e < mesh_.n_elements(); ++e) {
    const Eigen::Index offset = static_cast<Eigen::Index>(mesh_.node(e, 0, 0)) * k;
    Eigen::Map<Eigen::MatrixXd> fe(f.data() + offset, rows, nb);
    Eigen::Map<const Eigen::VectorXd> d_first(df_deta.data() + offset, rows);  // j = 0
    Eigen::Map<const Eigen::VectorXd> d_last(df_deta.data() + offset + rows * (nb - 1), rows);
    block.noalias() = fe * vt;
    block.noalias() += d_first * line_.d_minus.transpose();
    block.noalias() += d_last * line_.d_plus.transpose();
    fe = block;
  }
}

void Smoother::hermite_passes(Eigen::MatrixXd& f, const Eigen::MatrixXd& df_dxi,
                              const Eigen::MatrixXd& df_deta) const {
  xi_pass(f, df_dxi);
  eta_pass(f, df_deta);
}

void Smoother::smooth_geometry(const ReferenceGeometry& ref, Eigen::Matrix3Xd& x) const {
  Eigen::MatrixXd f = x;
  mesh_.average_coincident(f);                                           // eq. 3.7
  Eigen::MatrixXd A = strain_field(mesh_.d_xi(f), mesh_.d_eta(f), ref);  // eq. 3.8
  mesh_.average_coincident(A);
  const Eigen::MatrixXd t1_new = apply_tensor(A, ref.T1(), false);  // eq. 3.9
  const Eigen::MatrixXd t2_new = apply_tensor(A, ref.T2(), false);
  hermite_passes(f, t1_new, t2_new);  // eqs. 3.10-3.11
  x = f;
}

void Smoother::smooth_load(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& load) const {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh_, x);
  Eigen::MatrixXd f = load;
  mesh_.average_coincident(f);
  Eigen::MatrixXd G = gradient_field(g, mesh_.d_xi(f), mesh_.d_eta(f));  // eq. 3.12
  mesh_.average_coincident(G);
  const Eigen::MatrixXd f1_new = apply_tensor(G, g.t1, true);  // eq. 3.13
  const Eigen::MatrixXd f2_new = apply_tensor(G, g.t2, true);
  hermite_passes(f, f1_new, f2_new);
  load = f;
}

double strain_mismatch(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                       const Eigen::Matrix3Xd& x) {
  return mesh.coincident_mismatch(strain_field(mesh.d_xi(x), mesh.d_eta(x), ref));
}

double normal_mismatch(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  return mesh.coincident_mismatch(geometry::compute_first_order_geometry(mesh, x).n);
}

double gradient_mismatch(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                         const Eigen::Matrix3Xd& f) {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  return mesh.coincident_mismatch(gradient_field(g, mesh.d_xi(f), mesh.d_eta(f)));
}

}  // namespace vekta::mechanics
