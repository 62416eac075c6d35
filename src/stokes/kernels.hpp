#pragma once
// Free-space Stokes kernels [Pozrikidis1992 §2.2, §2.3], with r = x - x0 (field point minus
// target) and n the outward normal of the closed surface. With these signs
//   PV∮ T_ijk n_k dS = -4π δ_ij   for x0 on a smooth closed surface,
// which the double-layer translation identity test (tests/stokes) confirms numerically.
#include <Eigen/Core>
#include <cmath>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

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

#if defined(__AVX512F__)
/// 1/sqrt(r2) in 8 lanes: vrsqrt14pd (relative error < 2^-14) refined by two Newton steps
/// y <- (y/2)(3 - r2 y^2) (error ~ 2^-56, a few ulp) [Intel SDM vrsqrt14pd]; replaces the
/// vsqrtpd + vdivpd pair, whose throughput would bound the kernel. 1/r and 1/r^3 share it.
inline __m512d rsqrt_newton(__m512d r2) {
  const __m512d half = _mm512_set1_pd(0.5), three = _mm512_set1_pd(3.0);
  __m512d y = _mm512_rsqrt14_pd(r2);
  y = _mm512_mul_pd(_mm512_mul_pd(half, y), _mm512_fnmadd_pd(_mm512_mul_pd(r2, y), y, three));
  y = _mm512_mul_pd(_mm512_mul_pd(half, y), _mm512_fnmadd_pd(_mm512_mul_pd(r2, y), y, three));
  return y;
}

/// Lanes [0, n - q) of 8 starting at q are live.
inline __mmask8 tail_mask(Eigen::Index n, Eigen::Index q) {
  return n - q >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (n - q)) - 1u);
}
#endif

/// Σ_q S(x_q - x0) · g_q over q in [0, n): single-layer sum with g = Δf dS (no branches).
/// Sources past n in a vector tail are masked: their g loads as 0 and r^2 as 1.
inline Eigen::Vector3d stokeslet_sum(Soa3 x, Soa3 g, Eigen::Index n, const Eigen::Vector3d& x0) {
#if defined(__AVX512F__)
  __m512d ax = _mm512_setzero_pd(), ay = ax, az = ax;
  const __m512d x0x = _mm512_set1_pd(x0(0)), x0y = _mm512_set1_pd(x0(1)),
                x0z = _mm512_set1_pd(x0(2));
  const __m512d one = _mm512_set1_pd(1.0);
  for (Eigen::Index q = 0; q < n; q += 8) {
    const __mmask8 m = tail_mask(n, q);
    const __m512d rx = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, x.c[0] + q), x0x);
    const __m512d ry = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, x.c[1] + q), x0y);
    const __m512d rz = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, x.c[2] + q), x0z);
    const __m512d gx = _mm512_maskz_loadu_pd(m, g.c[0] + q),
                  gy = _mm512_maskz_loadu_pd(m, g.c[1] + q),
                  gz = _mm512_maskz_loadu_pd(m, g.c[2] + q);
    const __m512d r2 = _mm512_mask_blend_pd(
        m, one, _mm512_fmadd_pd(rz, rz, _mm512_fmadd_pd(ry, ry, _mm512_mul_pd(rx, rx))));
    const __m512d ir = rsqrt_newton(r2);
    const __m512d ir3 = _mm512_mul_pd(ir, _mm512_mul_pd(ir, ir));
    const __m512d rg =
        _mm512_mul_pd(_mm512_fmadd_pd(rz, gz, _mm512_fmadd_pd(ry, gy, _mm512_mul_pd(rx, gx))), ir3);
    ax = _mm512_fmadd_pd(rx, rg, _mm512_fmadd_pd(gx, ir, ax));
    ay = _mm512_fmadd_pd(ry, rg, _mm512_fmadd_pd(gy, ir, ay));
    az = _mm512_fmadd_pd(rz, rg, _mm512_fmadd_pd(gz, ir, az));
  }
  return {_mm512_reduce_add_pd(ax), _mm512_reduce_add_pd(ay), _mm512_reduce_add_pd(az)};
#else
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
#endif
}

/// Σ_q (u_q - u0)_i T_ijk(x_q - x0) m_qk over q in [0, n): double-layer sum with m = n dS,
/// i.e. Σ -6 r (r·(u_q-u0)) (r·m_q) / |r|^5 (no branches; tail lanes have m = 0).
inline Eigen::Vector3d stresslet_sum(Soa3 x, Soa3 m, Soa3 u, Eigen::Index n,
                                     const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
#if defined(__AVX512F__)
  __m512d ax = _mm512_setzero_pd(), ay = ax, az = ax;
  const __m512d x0x = _mm512_set1_pd(x0(0)), x0y = _mm512_set1_pd(x0(1)),
                x0z = _mm512_set1_pd(x0(2));
  const __m512d u0x = _mm512_set1_pd(u0(0)), u0y = _mm512_set1_pd(u0(1)),
                u0z = _mm512_set1_pd(u0(2));
  const __m512d one = _mm512_set1_pd(1.0), m6 = _mm512_set1_pd(-6.0);
  for (Eigen::Index q = 0; q < n; q += 8) {
    const __mmask8 k = tail_mask(n, q);
    const __m512d rx = _mm512_sub_pd(_mm512_maskz_loadu_pd(k, x.c[0] + q), x0x);
    const __m512d ry = _mm512_sub_pd(_mm512_maskz_loadu_pd(k, x.c[1] + q), x0y);
    const __m512d rz = _mm512_sub_pd(_mm512_maskz_loadu_pd(k, x.c[2] + q), x0z);
    const __m512d r2 = _mm512_mask_blend_pd(
        k, one, _mm512_fmadd_pd(rz, rz, _mm512_fmadd_pd(ry, ry, _mm512_mul_pd(rx, rx))));
    const __m512d ir = rsqrt_newton(r2);
    const __m512d ir2 = _mm512_mul_pd(ir, ir);
    const __m512d dux = _mm512_sub_pd(_mm512_maskz_loadu_pd(k, u.c[0] + q), u0x);
    const __m512d duy = _mm512_sub_pd(_mm512_maskz_loadu_pd(k, u.c[1] + q), u0y);
    const __m512d duz = _mm512_sub_pd(_mm512_maskz_loadu_pd(k, u.c[2] + q), u0z);
    const __m512d ru = _mm512_fmadd_pd(rz, duz, _mm512_fmadd_pd(ry, duy, _mm512_mul_pd(rx, dux)));
    const __m512d rm =
        _mm512_fmadd_pd(rz, _mm512_maskz_loadu_pd(k, m.c[2] + q),
                        _mm512_fmadd_pd(ry, _mm512_maskz_loadu_pd(k, m.c[1] + q),
                                        _mm512_mul_pd(rx, _mm512_maskz_loadu_pd(k, m.c[0] + q))));
    const __m512d s = _mm512_mul_pd(_mm512_mul_pd(m6, _mm512_mul_pd(ru, rm)),
                                    _mm512_mul_pd(ir, _mm512_mul_pd(ir2, ir2)));
    ax = _mm512_fmadd_pd(s, rx, ax);
    ay = _mm512_fmadd_pd(s, ry, ay);
    az = _mm512_fmadd_pd(s, rz, az);
  }
  return {_mm512_reduce_add_pd(ax), _mm512_reduce_add_pd(ay), _mm512_reduce_add_pd(az)};
#else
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
#endif
}

}  // namespace vekta::stokes
