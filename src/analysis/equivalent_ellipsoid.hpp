#pragma once
// The equivalent ellipsoid of a closed surface (docs/method.md §7; [Ramanujan1998], [Lac2004]).
#include <Eigen/Core>

namespace vekta::analysis {

/// Semi-axes and inclination of the ellipsoid with the same volume-normalized second moments.
struct EquivalentEllipsoid {
  double L = 0, W = 0, S = 0;  // semi-axes sqrt(5 eig(M)), L >= W >= S
  double D = 0;                // Taylor deformation (L - S)/(L + S)
  double phi_deg = 0;          // major axis of the xz projection, from x towards z, (-90, 90]
  double L_xy = 0, B_xy = 0;   // semi-axes of the ellipse projected on the xy plane
  double D_xy = 0;             // (L_xy - B_xy)/(L_xy + B_xy): what an ektacytometer sees
  Eigen::Matrix3d axes;        // columns: unit directions of L, W, S
};

/// From M = <(x-c)(x-c)^T> over the enclosed volume. For a solid ellipsoid 5M is its shape
/// matrix Q (x^T Q^{-1} x <= 1), and the xy block of Q is the shape matrix of its xy projection,
/// so D_xy is exact for ellipsoids.
EquivalentEllipsoid equivalent_ellipsoid(const Eigen::Matrix3d& second_moment);

}  // namespace vekta::analysis
