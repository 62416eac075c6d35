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

 private:
  /// Apply A (along xi) and B (along eta), each [M, N_B], to every element of `field`.
  Eigen::MatrixXd apply(const Eigen::Ref<const Eigen::MatrixXd>& field, const Eigen::MatrixXd& A,
                        const Eigen::MatrixXd& B) const;
  int n_b_, m_, n_elements_;
  Eigen::MatrixXd interp_;  // [M, N_B]: h_i at the GL points
  Eigen::MatrixXd deriv_;   // [M, N_B]: h_i' at the GL points
  Eigen::VectorXd weights_;
};

}  // namespace vekta::geometry
