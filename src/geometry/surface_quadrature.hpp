#pragma once
// Tensor-product Gauss-Legendre quadrature on every element of a spectral surface.
//
// GLL quadrature on the N_B basis nodes is exact only to degree 2 N_B - 3, and on the
// erythrocyte rim that limits the area to ~1e-6 at N_B = 12; integrating the same spectral
// interpolant on M > N_B Gauss-Legendre points per direction removes that error.
// Layout of quadrature-point fields: [k, N_E * M^2], point (p, q) of element e is column
// e * M^2 + p + M * q.
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"

namespace vekta::geometry {

/// Apply A (along xi) and B (along eta), each [M, N_B], to every one of `n_elements` elements of
/// `field` [k, N_E N_B^2] (basis-node layout), into out [k, N_E M^2] (column e M^2 + p + M q,
/// the layout of a mesh with M nodes per direction too); a per-thread scratch avoids allocation.
template <class Out>
void apply_tensor_product(const Eigen::Ref<const Eigen::MatrixXd>& field, const Eigen::MatrixXd& A,
                          const Eigen::MatrixXd& B, int n_elements, Out& out) {
  const int n_b = static_cast<int>(A.cols()), m = static_cast<int>(A.rows());
  const Eigen::Index k = field.rows(), nn = Eigen::Index{n_b} * n_b, mm = Eigen::Index{m} * m;
  thread_local Eigen::MatrixXd tmp;  // [k M, N_B]: after the xi pass, row r + k p, column j
  if (tmp.rows() != k * m || tmp.cols() != n_b) tmp.resize(k * m, n_b);
  for (int e = 0; e < n_elements; ++e) {
    // xi pass: tmp(r + k p, j) = Σ_i A(p, i) f(r, e, i, j)
    for (int j = 0; j < n_b; ++j)
      for (int p = 0; p < m; ++p)
        for (Eigen::Index r = 0; r < k; ++r) {
          double acc = 0.0;
          for (int i = 0; i < n_b; ++i) acc += A(p, i) * field(r, e * nn + j * n_b + i);
          tmp(r + k * p, j) = acc;
        }
    // eta pass: out(r, e M^2 + p + M q) = Σ_j tmp(r + k p, j) B(q, j)
    for (int q = 0; q < m; ++q)
      for (int p = 0; p < m; ++p)
        for (Eigen::Index r = 0; r < k; ++r) {
          double acc = 0.0;
          for (int j = 0; j < n_b; ++j) acc += tmp(r + k * p, j) * B(q, j);
          out(r, e * mm + p + m * q) = acc;
        }
  }
}

class SurfaceQuadrature {
 public:
  SurfaceQuadrature(const SurfaceMesh& mesh, int m);

  int points_per_direction() const { return m_; }
  int n_points() const { return n_elements_ * m_ * m_; }
  /// Parametric weights w_p w_q per point, shape [N_E M^2].
  const Eigen::VectorXd& parametric_weights() const { return weights_; }

  /// Interpolate a basis-node field [k, N_E N_B^2] to the quadrature points [k, N_E M^2].
  Eigen::MatrixXd values(const Eigen::Ref<const Eigen::MatrixXd>& field) const;
  /// Its parametric derivatives at the quadrature points.
  Eigen::MatrixXd d_xi(const Eigen::Ref<const Eigen::MatrixXd>& field) const;
  Eigen::MatrixXd d_eta(const Eigen::Ref<const Eigen::MatrixXd>& field) const;
  /// The same into `out` (shape [k, N_E M^2], any storage order), without allocating.
  void values(const Eigen::Ref<const Eigen::MatrixXd>& field,
              Eigen::Ref<Eigen::MatrixXd> out) const;
  template <class Out>
  void values_into(const Eigen::Ref<const Eigen::MatrixXd>& field, Out& out) const {
    apply(field, interp_, interp_, out);
  }
  template <class Out>
  void d_xi_into(const Eigen::Ref<const Eigen::MatrixXd>& field, Out& out) const {
    apply(field, deriv_, interp_, out);
  }
  template <class Out>
  void d_eta_into(const Eigen::Ref<const Eigen::MatrixXd>& field, Out& out) const {
    apply(field, interp_, deriv_, out);
  }
  /// h_i at the 1-D Gauss-Legendre points, [M, N_B]; point (p, q) of an element is at
  /// (xi_p, eta_q) and carries weight w_p w_q.
  const Eigen::MatrixXd& interpolation() const { return interp_; }

 private:
  /// Apply A (along xi) and B (along eta), each [M, N_B], to every element of `field`, into
  /// out [k, N_E M^2] (column e M^2 + p + M q); a per-thread scratch line avoids allocation.
  template <class Out>
  void apply(const Eigen::Ref<const Eigen::MatrixXd>& field, const Eigen::MatrixXd& A,
             const Eigen::MatrixXd& B, Out& out) const {
    apply_tensor_product(field, A, B, n_elements_, out);
  }
  int n_b_, m_, n_elements_;
  Eigen::MatrixXd interp_;  // [M, N_B]: h_i at the GL points
  Eigen::MatrixXd deriv_;   // [M, N_B]: h_i' at the GL points
  Eigen::VectorXd weights_;
};

}  // namespace vekta::geometry
