#pragma once
// Moving a surface field to a finer (or coarser) spectral mesh of the same topology.
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"

namespace vekta::geometry {

/// The field `f` of mesh `from` (shape [k, from.n_nodes()]) at the nodes of `to`, which has
/// the same topology and any N_B: on each element, the tensor-product Lagrange interpolant of
/// its N_B^2 values evaluated at the GLL nodes of `to`. A polynomial of degree < from.n_b() in
/// each parametric direction is moved exactly; the copies at shared edges stay equal (each
/// edge's trace depends on its own nodes only) and are averaged to round-off.
Eigen::MatrixXd interpolate_to_mesh(const SurfaceMesh& from,
                                    const Eigen::Ref<const Eigen::MatrixXd>& f,
                                    const SurfaceMesh& to);

}  // namespace vekta::geometry
