#pragma once
// Surface integrals over a closed spectral surface, by GLL quadrature on each element.
#include <Eigen/Core>

#include "geometry/surface_geometry.hpp"

namespace vekta::geometry {

/// Volume integrals reduced to the surface by the divergence theorem.
struct VolumeMoments {
  double area = 0.0;              // ∮ dS
  double volume = 0.0;            // (1/3) ∮ x·n dS
  Eigen::Vector3d centroid;       // (1/V) ∫ x dV = (1/2V) ∮ x_i² n_i dS (no sum)
  Eigen::Matrix3d second_moment;  // M = (1/V) ∫ (x-c)(x-c)^T dV = (1/5V) ∮ y y^T (y·n) dS, y = x-c
};

VolumeMoments volume_moments(const Eigen::Matrix3Xd& x, const SurfaceGeometry& g);

/// ∮ f dS of a scalar field, shape [N].
double integrate(const Eigen::VectorXd& f, const SurfaceGeometry& g);

}  // namespace vekta::geometry
