#include "instrument/silhouette.hpp"

#include <algorithm>

#include "spectral/lagrange.hpp"

namespace vekta::instrument {

std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

std::vector<std::array<double, 2>> xy_silhouette(const geometry::SurfaceMesh& mesh,
                                                 const Eigen::Matrix3Xd& x_um, int samples) {
  const spectral::LagrangeBasis basis(mesh.gll().nodes);
  const Eigen::MatrixXd L =
      basis.interpolation_matrix(Eigen::VectorXd::LinSpaced(samples, -1.0, 1.0));
  const int nb = mesh.n_b();
  std::vector<std::array<double, 2>> pts;
  for (int e = 0; e < mesh.n_elements(); ++e) {
    Eigen::MatrixXd X(nb, nb), Y(nb, nb);  // [i, j] nodal x and y of element e
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i) {
        X(i, j) = x_um(0, mesh.node(e, i, j));
        Y(i, j) = x_um(1, mesh.node(e, i, j));
      }
    const Eigen::MatrixXd xs = L * X * L.transpose(), ys = L * Y * L.transpose();
    for (int q = 0; q < samples; ++q)
      for (int p = 0; p < samples; ++p) pts.push_back({xs(p, q), ys(p, q)});
  }
  return convex_hull(std::move(pts));
}

optics::Mask silhouette_mask(const std::vector<std::array<double, 2>>& outline_um, int n,
                             double pixel_um) {
  double cx = 0, cy = 0;
  for (const auto& v : outline_um) {
    cx += v[0];
    cy += v[1];
  }
  cx /= static_cast<double>(outline_um.size());
  cy /= static_cast<double>(outline_um.size());
  std::vector<std::array<double, 2>> centred;
  for (const auto& v : outline_um) centred.push_back({v[0] - cx, v[1] - cy});
  return optics::rasterise_polygon(n, pixel_um, centred);
}

}  // namespace vekta::instrument
