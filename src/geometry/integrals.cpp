#include "geometry/integrals.hpp"

namespace vekta::geometry {

double integrate(const Eigen::VectorXd& f, const SurfaceGeometry& g) {
  return f.dot(g.dS);
}

VolumeMoments volume_moments(const Eigen::Matrix3Xd& x, const SurfaceGeometry& g) {
  VolumeMoments m;
  m.area = g.dS.sum();
  const Eigen::VectorXd xn = (x.cwiseProduct(g.n)).colwise().sum().transpose();
  m.volume = xn.dot(g.dS) / 3.0;
  // ∫ x_i dV = ½ ∮ x_i² n_i dS, since ∇·(½ x_i² e_i) = x_i.
  const Eigen::Matrix3Xd x2n = x.cwiseProduct(x).cwiseProduct(g.n);
  m.centroid = 0.5 * (x2n * g.dS) / m.volume;
  // ∫ y_i y_j dV = (1/5) ∮ y_i y_j (y·n) dS, since ∇·(y_i y_j y) = 5 y_i y_j.
  const Eigen::Matrix3Xd y = x.colwise() - m.centroid;
  const Eigen::VectorXd w = ((y.cwiseProduct(g.n)).colwise().sum().transpose()).cwiseProduct(g.dS);
  m.second_moment = (y * w.asDiagonal() * y.transpose()) / (5.0 * m.volume);
  return m;
}

}  // namespace vekta::geometry
