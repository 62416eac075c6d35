#pragma once
// Free-space Stokes kernels [Pozrikidis1992 §2.2, §2.3], with r = x - x0 (field point minus
// target) and n the outward normal of the closed surface. With these signs
//   PV∮ T_ijk n_k dS = -4π δ_ij   for x0 on a smooth closed surface,
// which the double-layer translation identity test (tests/stokes) confirms numerically.
#include <Eigen/Core>
#include <cmath>

namespace vekta::stokes {

/// Stokeslet S_ij(r) = δ_ij / |r| + r_i r_j / |r|^3.
inline Eigen::Matrix3d stokeslet(const Eigen::Vector3d& r) {
  const double ir = 1.0 / r.norm();
  return ir * Eigen::Matrix3d::Identity() + (ir * ir * ir) * r * r.transpose();
}

/// Stresslet contracted with a normal: (T·n)_ij = T_ijk n_k = -6 r_i r_j (r·n) / |r|^5.
inline Eigen::Matrix3d stresslet_normal(const Eigen::Vector3d& r, const Eigen::Vector3d& n) {
  const double r2 = r.squaredNorm();
  return (-6.0 * r.dot(n) / (r2 * r2 * std::sqrt(r2))) * r * r.transpose();
}

/// Structure-of-arrays view of a 3-component point field: c[k][q] is component k of point q.
struct Soa3 {
  const double* c[3];
  Soa3 offset(Eigen::Index q) const { return {{c[0] + q, c[1] + q, c[2] + q}}; }
};

/// Σ_q S(x_q - x0) · g_q over q in [0, n): single-layer sum with g = Δf dS (no branches).
inline Eigen::Vector3d stokeslet_sum(Soa3 x, Soa3 g, Eigen::Index n, const Eigen::Vector3d& x0) {
  double ax = 0, ay = 0, az = 0;
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2);
#pragma omp simd reduction(+ : ax, ay, az)
  for (Eigen::Index q = 0; q < n; ++q) {
    const double rx = x.c[0][q] - x0x, ry = x.c[1][q] - x0y, rz = x.c[2][q] - x0z;
    const double ir = 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz);
    const double gx = g.c[0][q], gy = g.c[1][q], gz = g.c[2][q];
    const double rg = (rx * gx + ry * gy + rz * gz) * ir * ir * ir;
    ax += gx * ir + rx * rg;
    ay += gy * ir + ry * rg;
    az += gz * ir + rz * rg;
  }
  return {ax, ay, az};
}

/// Σ_q (u_q - u0)_i T_ijk(x_q - x0) m_qk over q in [0, n): double-layer sum with m = n dS,
/// i.e. Σ -6 r (r·(u_q-u0)) (r·m_q) / |r|^5 (no branches).
inline Eigen::Vector3d stresslet_sum(Soa3 x, Soa3 m, Soa3 u, Eigen::Index n,
                                     const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
  double ax = 0, ay = 0, az = 0;
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2);
  const double u0x = u0(0), u0y = u0(1), u0z = u0(2);
#pragma omp simd reduction(+ : ax, ay, az)
  for (Eigen::Index q = 0; q < n; ++q) {
    const double rx = x.c[0][q] - x0x, ry = x.c[1][q] - x0y, rz = x.c[2][q] - x0z;
    const double r2 = rx * rx + ry * ry + rz * rz;
    const double ir = 1.0 / std::sqrt(r2);
    const double ir2 = ir * ir;
    const double ru = rx * (u.c[0][q] - u0x) + ry * (u.c[1][q] - u0y) + rz * (u.c[2][q] - u0z);
    const double rm = rx * m.c[0][q] + ry * m.c[1][q] + rz * m.c[2][q];
    const double s = -6.0 * ru * rm * ir * ir2 * ir2;
    ax += s * rx;
    ay += s * ry;
    az += s * rz;
  }
  return {ax, ay, az};
}

}  // namespace vekta::stokes
