#include "analysis/shape_diagnostics.hpp"

#include "geometry/integrals.hpp"
#include "geometry/surface_geometry.hpp"

namespace vekta::analysis {

ShapeDiagnostics shape_diagnostics(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  return shape_diagnostics(geometry::SurfaceQuadrature(mesh, 2 * mesh.n_b()), x);
}

ShapeDiagnostics shape_diagnostics(const geometry::SurfaceQuadrature& quad,
                                   const Eigen::Matrix3Xd& x) {
  const geometry::SurfaceGeometry g = geometry::compute_quadrature_geometry(quad, x);
  const geometry::VolumeMoments m = geometry::volume_moments(quad.values(x), g);
  ShapeDiagnostics d;
  d.area = m.area;
  d.volume = m.volume;
  d.centroid = m.centroid;
  d.ellipsoid = equivalent_ellipsoid(m.second_moment);
  return d;
}

ShapeDiagnostics ShapeDiagnostics::scaled(double f) const {
  ShapeDiagnostics d = *this;
  d.area *= f * f;
  d.volume *= f * f * f;
  d.centroid *= f;
  for (double* v :
       {&d.ellipsoid.L, &d.ellipsoid.W, &d.ellipsoid.S, &d.ellipsoid.L_xy, &d.ellipsoid.B_xy})
    *v *= f;
  return d;
}

nlohmann::json to_json(const ShapeDiagnostics& d) {
  return {{"area", d.area},           {"volume", d.volume},
          {"L", d.ellipsoid.L},       {"W", d.ellipsoid.W},
          {"S", d.ellipsoid.S},       {"D", d.ellipsoid.D},
          {"D_xy", d.ellipsoid.D_xy}, {"phi_deg", d.ellipsoid.phi_deg}};
}

}  // namespace vekta::analysis
