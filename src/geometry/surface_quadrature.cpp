#include "geometry/surface_quadrature.hpp"

#include "spectral/lagrange.hpp"

namespace vekta::geometry {

SurfaceQuadrature::SurfaceQuadrature(const SurfaceMesh& mesh, int m)
    : n_b_(mesh.n_b()), m_(m), n_elements_(mesh.n_elements()) {
  const spectral::Rule1D gl = spectral::gauss_legendre(m);
  const spectral::LagrangeBasis basis(mesh.gll().nodes);
  interp_ = basis.interpolation_matrix(gl.nodes);
  deriv_ = basis.derivative_matrix(gl.nodes);
  weights_.resize(n_points());
  for (int e = 0; e < n_elements_; ++e)
    for (int q = 0; q < m; ++q)
      for (int p = 0; p < m; ++p) weights_(e * m * m + p + m * q) = gl.weights(p) * gl.weights(q);
}

Eigen::MatrixXd SurfaceQuadrature::apply(const Eigen::Ref<const Eigen::MatrixXd>& field,
                                         const Eigen::MatrixXd& A,
                                         const Eigen::MatrixXd& B) const {
  const Eigen::Index k = field.rows();
  const Eigen::Index nn = n_b_ * n_b_, mm = m_ * m_;
  Eigen::MatrixXd out(k, n_elements_ * mm);
  Eigen::MatrixXd tmp(k * m_, n_b_);  // [k M, N_B]: after the xi pass, row r + k p, column j
  const Eigen::MatrixXd At = A.transpose(), Bt = B.transpose();
  for (int e = 0; e < n_elements_; ++e) {
    // xi pass: for each eta-line j, [k, N_B] * A^T -> [k, M].
    for (int j = 0; j < n_b_; ++j)
      tmp.middleRows(0, k * m_).col(j) =
          Eigen::Map<const Eigen::VectorXd>(
              Eigen::MatrixXd(field.middleCols(e * nn + j * n_b_, n_b_) * At).data(), k * m_);
    // eta pass: [k M, N_B] * B^T -> [k M, M], which is the [k, M^2] element block.
    Eigen::Map<Eigen::MatrixXd>(out.data() + e * mm * k, k * m_, m_).noalias() = tmp * Bt;
  }
  return out;
}

Eigen::MatrixXd SurfaceQuadrature::values(const Eigen::Ref<const Eigen::MatrixXd>& f) const {
  return apply(f, interp_, interp_);
}
Eigen::MatrixXd SurfaceQuadrature::d_xi(const Eigen::Ref<const Eigen::MatrixXd>& f) const {
  return apply(f, deriv_, interp_);
}
Eigen::MatrixXd SurfaceQuadrature::d_eta(const Eigen::Ref<const Eigen::MatrixXd>& f) const {
  return apply(f, interp_, deriv_);
}

}  // namespace vekta::geometry
