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

Eigen::MatrixXd SurfaceQuadrature::values(const Eigen::Ref<const Eigen::MatrixXd>& f) const {
  Eigen::MatrixXd out(f.rows(), n_points());
  apply(f, interp_, interp_, out);
  return out;
}
void SurfaceQuadrature::values(const Eigen::Ref<const Eigen::MatrixXd>& f,
                               Eigen::Ref<Eigen::MatrixXd> out) const {
  apply(f, interp_, interp_, out);
}
Eigen::MatrixXd SurfaceQuadrature::d_xi(const Eigen::Ref<const Eigen::MatrixXd>& f) const {
  Eigen::MatrixXd out(f.rows(), n_points());
  apply(f, deriv_, interp_, out);
  return out;
}
Eigen::MatrixXd SurfaceQuadrature::d_eta(const Eigen::Ref<const Eigen::MatrixXd>& f) const {
  Eigen::MatrixXd out(f.rows(), n_points());
  apply(f, interp_, deriv_, out);
  return out;
}

}  // namespace vekta::geometry
