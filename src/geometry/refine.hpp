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

/// A deformed shape x of mesh `from` on mesh `to`, moved by its displacement from the rest
/// shape: rest_to + interpolate_to_mesh(from, x - rest_from, to), where rest_from and rest_to
/// are the rest shape at each mesh's own nodes (shape [3, N] of each mesh). A cell at rest stays
/// exactly at rest. Interpolating x itself instead carries the coarse mesh's interpolant of the
/// rest shape onto the finer mesh, and its difference from the finer rest shape loads the
/// membrane as a strain that the coarse run never had.
Eigen::Matrix3Xd interpolate_displacement_to_mesh(const SurfaceMesh& from,
                                                  const Eigen::Matrix3Xd& x,
                                                  const Eigen::Matrix3Xd& rest_from,
                                                  const SurfaceMesh& to,
                                                  const Eigen::Matrix3Xd& rest_to);

}  // namespace vekta::geometry
