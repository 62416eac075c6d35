#pragma once
// The projected cell seen by the instrument: the silhouette of a spectral surface on the xy
// plane, for the diffraction pattern (docs/method.md §9).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/surface_mesh.hpp"
#include "instrument/diffraction.hpp"

namespace vekta::instrument {

/// Convex hull (counter-clockwise, Andrew's monotone chain) of points in the plane.
std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> points);

/// The xy silhouette of the surface with nodes x (shape [3, N], lengths in µm), sampled on
/// `samples` x `samples` parametric points per element through the Lagrange interpolant. The
/// projection of a red cell tank-treading in shear is convex, so the silhouette is the convex
/// hull of the projected samples (an approximation for non-convex outlines).
std::vector<std::array<double, 2>> xy_silhouette(const geometry::SurfaceMesh& mesh,
                                                 const Eigen::Matrix3Xd& x_um, int samples = 16);

/// Rasterised silhouette, centred on the centroid of the outline: an n x n mask.
optics::Mask silhouette_mask(const std::vector<std::array<double, 2>>& outline_um, int n,
                             double pixel_um);

}  // namespace vekta::instrument
