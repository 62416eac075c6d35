#include "geometry/refine.hpp"

#include <stdexcept>
#include <string>

#include "geometry/surface_quadrature.hpp"
#include "spectral/lagrange.hpp"

namespace vekta::geometry {

Eigen::MatrixXd interpolate_to_mesh(const SurfaceMesh& from,
                                    const Eigen::Ref<const Eigen::MatrixXd>& f,
                                    const SurfaceMesh& to) {
  if (from.n_elements() != to.n_elements())
    throw std::invalid_argument("interpolate_to_mesh: " + std::to_string(from.n_elements()) +
                                " elements into " + std::to_string(to.n_elements()));
  if (f.cols() != from.n_nodes())
    throw std::invalid_argument("interpolate_to_mesh: field has " + std::to_string(f.cols()) +
                                " columns, mesh " + std::to_string(from.n_nodes()) + " nodes");
  // P(a, i) = h_i(y_a): the coarse basis at the target's GLL nodes, in both directions.
  const Eigen::MatrixXd P =
      spectral::LagrangeBasis(from.gll().nodes).interpolation_matrix(to.gll().nodes);
  Eigen::MatrixXd g(f.rows(), to.n_nodes());
  apply_tensor_product(f, P, P, from.n_elements(), g);
  to.average_coincident(g);
  return g;
}

Eigen::Matrix3Xd interpolate_displacement_to_mesh(const SurfaceMesh& from,
                                                  const Eigen::Matrix3Xd& x,
                                                  const Eigen::Matrix3Xd& rest_from,
                                                  const SurfaceMesh& to,
                                                  const Eigen::Matrix3Xd& rest_to) {
  if (rest_from.cols() != x.cols() || rest_to.cols() != to.n_nodes())
    throw std::invalid_argument(
        "interpolate_displacement_to_mesh: rest shapes of " + std::to_string(rest_from.cols()) +
        " and " + std::to_string(rest_to.cols()) + " nodes for meshes of " +
        std::to_string(from.n_nodes()) + " and " + std::to_string(to.n_nodes()));
  const Eigen::MatrixXd d = interpolate_to_mesh(from, x - rest_from, to);
  return rest_to + d;
}

}  // namespace vekta::geometry
