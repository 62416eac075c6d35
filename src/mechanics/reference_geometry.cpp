#include "mechanics/reference_geometry.hpp"

#include <stdexcept>

#include "geometry/surface_geometry.hpp"

namespace vekta::mechanics {

ReferenceGeometry::ReferenceGeometry(const geometry::SurfaceMesh& mesh,
                                     const Eigen::Matrix3Xd& x_ref)
    : x_ref_(x_ref) {
  if (x_ref.cols() != mesh.n_nodes())
    throw std::invalid_argument("ReferenceGeometry: x_ref has the wrong number of nodes");
  geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x_ref);
  T1_ = std::move(g.t1);
  T2_ = std::move(g.t2);
  Tc1_ = std::move(g.tc1);
  Tc2_ = std::move(g.tc2);
}

}  // namespace vekta::mechanics
