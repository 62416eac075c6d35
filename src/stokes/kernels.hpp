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

#if defined(__AVX512F__)
namespace detail {

/// The target-relative part of a kernel at 8 source points [q, q + 8): r = x - x0 and powers of
/// 1/|r|, shared by the densities summed at those points. Masked lanes have r² = 1.
struct KernelPoints {
  __mmask8 mask;
  __m512d rx, ry, rz, ir;
};

inline KernelPoints kernel_points(Soa3 x, Eigen::Index n, Eigen::Index q, __m512d x0x, __m512d x0y,
                                  __m512d x0z) {
  KernelPoints p;
  p.mask = tail_mask(n, q);
  p.rx = _mm512_sub_pd(_mm512_maskz_loadu_pd(p.mask, x.c[0] + q), x0x);
  p.ry = _mm512_sub_pd(_mm512_maskz_loadu_pd(p.mask, x.c[1] + q), x0y);
  p.rz = _mm512_sub_pd(_mm512_maskz_loadu_pd(p.mask, x.c[2] + q), x0z);
  const __m512d r2 = _mm512_mask_blend_pd(
      p.mask, _mm512_set1_pd(1.0),
      _mm512_fmadd_pd(p.rz, p.rz, _mm512_fmadd_pd(p.ry, p.ry, _mm512_mul_pd(p.rx, p.rx))));
  p.ir = rsqrt_newton(r2);
  return p;
}

/// a += S(r) · g at the points p, with ir3 = 1/|r|^3.
inline void stokeslet_add(const KernelPoints& p, __m512d ir3, Soa3 g, Eigen::Index q, __m512d& ax,
                          __m512d& ay, __m512d& az) {
  const __m512d gx = _mm512_maskz_loadu_pd(p.mask, g.c[0] + q),
                gy = _mm512_maskz_loadu_pd(p.mask, g.c[1] + q),
                gz = _mm512_maskz_loadu_pd(p.mask, g.c[2] + q);
  const __m512d rg = _mm512_mul_pd(
      _mm512_fmadd_pd(p.rz, gz, _mm512_fmadd_pd(p.ry, gy, _mm512_mul_pd(p.rx, gx))), ir3);
  ax = _mm512_fmadd_pd(p.rx, rg, _mm512_fmadd_pd(gx, p.ir, ax));
  ay = _mm512_fmadd_pd(p.ry, rg, _mm512_fmadd_pd(gy, p.ir, ay));
  az = _mm512_fmadd_pd(p.rz, rg, _mm512_fmadd_pd(gz, p.ir, az));
}

/// a += -6 r (r·(u - u0)) (r·m) / |r|^5 at the points p, given rm = r·m and ir5 = 1/|r|^5.
inline void stresslet_add(const KernelPoints& p, __m512d rm, __m512d ir5, Soa3 u, Eigen::Index q,
                          __m512d u0x, __m512d u0y, __m512d u0z, __m512d& ax, __m512d& ay,
                          __m512d& az) {
  const __m512d dux = _mm512_sub_pd(_mm512_maskz_loadu_pd(p.mask, u.c[0] + q), u0x);
  const __m512d duy = _mm512_sub_pd(_mm512_maskz_loadu_pd(p.mask, u.c[1] + q), u0y);
  const __m512d duz = _mm512_sub_pd(_mm512_maskz_loadu_pd(p.mask, u.c[2] + q), u0z);
  const __m512d ru =
      _mm512_fmadd_pd(p.rz, duz, _mm512_fmadd_pd(p.ry, duy, _mm512_mul_pd(p.rx, dux)));
  const __m512d s = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(-6.0), _mm512_mul_pd(ru, rm)), ir5);
  ax = _mm512_fmadd_pd(s, p.rx, ax);
  ay = _mm512_fmadd_pd(s, p.ry, ay);
  az = _mm512_fmadd_pd(s, p.rz, az);
}

/// r·m and 1/|r|^5 at the points p: the double layer's density-independent factors.
inline void stresslet_factors(const KernelPoints& p, Soa3 m, Eigen::Index q, __m512d& rm,
                              __m512d& ir5) {
  rm = _mm512_fmadd_pd(
      p.rz, _mm512_maskz_loadu_pd(p.mask, m.c[2] + q),
      _mm512_fmadd_pd(p.ry, _mm512_maskz_loadu_pd(p.mask, m.c[1] + q),
                      _mm512_mul_pd(p.rx, _mm512_maskz_loadu_pd(p.mask, m.c[0] + q))));
  const __m512d ir2 = _mm512_mul_pd(p.ir, p.ir);
  ir5 = _mm512_mul_pd(p.ir, _mm512_mul_pd(ir2, ir2));
}

/// The sum of the 8 lanes in the association of GCC's _mm512_reduce_add_pd (halves, then
/// quarters, then the last pair), written out: that intrinsic's _mm256_undefined_pd trips
/// -Wuninitialized in GCC 12 once inlined into an array of accumulators.
inline double reduce_add(__m512d v) {
  alignas(64) double a[8];
  _mm512_store_pd(a, v);
  const double h0 = a[4] + a[0], h1 = a[5] + a[1], h2 = a[6] + a[2], h3 = a[7] + a[3];
  return (h2 + h0) + (h3 + h1);
}

inline Eigen::Vector3d reduce(__m512d ax, __m512d ay, __m512d az) {
  return {reduce_add(ax), reduce_add(ay), reduce_add(az)};
}

}  // namespace detail
#endif

/// Σ_q S(x_q - x0) · g_q over q in [0, n) for each of D densities g[d] on the same points:
/// the single-layer sum with g = Δf dS (no branches; sources past n in a vector tail are masked,
/// their g loads as 0 and r^2 as 1). The target-relative part is computed once for all D, and each
/// density's sum takes the same products in the same order for any D (bit for bit on the AVX-512
/// path), so a paired evaluation equals single ones.
template <int D>
void stokeslet_sums(Soa3 x, const Soa3 (&g)[D], Eigen::Index n, const Eigen::Vector3d& x0,
                    Eigen::Vector3d (&out)[D]) {
#if defined(__AVX512F__)
  __m512d ax[D], ay[D], az[D];
  for (int d = 0; d < D; ++d) ax[d] = ay[d] = az[d] = _mm512_setzero_pd();
  const __m512d x0x = _mm512_set1_pd(x0(0)), x0y = _mm512_set1_pd(x0(1)),
                x0z = _mm512_set1_pd(x0(2));
  for (Eigen::Index q = 0; q < n; q += 8) {
    const detail::KernelPoints p = detail::kernel_points(x, n, q, x0x, x0y, x0z);
    const __m512d ir3 = _mm512_mul_pd(p.ir, _mm512_mul_pd(p.ir, p.ir));
    for (int d = 0; d < D; ++d) detail::stokeslet_add(p, ir3, g[d], q, ax[d], ay[d], az[d]);
  }
  for (int d = 0; d < D; ++d) out[d] = detail::reduce(ax[d], ay[d], az[d]);
#else
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2);
  for (int d = 0; d < D; ++d) {
    double ax = 0, ay = 0, az = 0;
#pragma omp simd reduction(+ : ax, ay, az)
    for (Eigen::Index q = 0; q < n; ++q) {
      const double rx = x.c[0][q] - x0x, ry = x.c[1][q] - x0y, rz = x.c[2][q] - x0z;
      const double ir = 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz);
      const double gx = g[d].c[0][q], gy = g[d].c[1][q], gz = g[d].c[2][q];
      const double rg = (rx * gx + ry * gy + rz * gz) * ir * ir * ir;
      ax += gx * ir + rx * rg;
      ay += gy * ir + ry * rg;
      az += gz * ir + rz * rg;
    }
    out[d] = {ax, ay, az};
  }
#endif
}

inline Eigen::Vector3d stokeslet_sum(Soa3 x, Soa3 g, Eigen::Index n, const Eigen::Vector3d& x0) {
  const Soa3 gs[1] = {g};
  Eigen::Vector3d out[1];
  stokeslet_sums<1>(x, gs, n, x0, out);
  return out[0];
}

/// Σ_q (u_q - u0)_i T_ijk(x_q - x0) m_qk over q in [0, n) for each of D densities u[d] (target
/// values u0[d]) on the same points: the double-layer sum with m = n dS, i.e.
/// Σ -6 r (r·(u_q-u0)) (r·m_q) / |r|^5 (no branches; tail lanes have m = 0). As stokeslet_sums,
/// r, r·m and 1/|r|^5 are shared and each sum is the same for any D.
template <int D>
void stresslet_sums(Soa3 x, Soa3 m, const Soa3 (&u)[D], Eigen::Index n, const Eigen::Vector3d& x0,
                    const Eigen::Vector3d (&u0)[D], Eigen::Vector3d (&out)[D]) {
#if defined(__AVX512F__)
  __m512d ax[D], ay[D], az[D], u0x[D], u0y[D], u0z[D];
  for (int d = 0; d < D; ++d) {
    ax[d] = ay[d] = az[d] = _mm512_setzero_pd();
    u0x[d] = _mm512_set1_pd(u0[d](0));
    u0y[d] = _mm512_set1_pd(u0[d](1));
    u0z[d] = _mm512_set1_pd(u0[d](2));
  }
  const __m512d x0x = _mm512_set1_pd(x0(0)), x0y = _mm512_set1_pd(x0(1)),
                x0z = _mm512_set1_pd(x0(2));
  for (Eigen::Index q = 0; q < n; q += 8) {
    const detail::KernelPoints p = detail::kernel_points(x, n, q, x0x, x0y, x0z);
    __m512d rm, ir5;
    detail::stresslet_factors(p, m, q, rm, ir5);
    for (int d = 0; d < D; ++d)
      detail::stresslet_add(p, rm, ir5, u[d], q, u0x[d], u0y[d], u0z[d], ax[d], ay[d], az[d]);
  }
  for (int d = 0; d < D; ++d) out[d] = detail::reduce(ax[d], ay[d], az[d]);
#else
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2);
  for (int d = 0; d < D; ++d) {
    const double u0x = u0[d](0), u0y = u0[d](1), u0z = u0[d](2);
    double ax = 0, ay = 0, az = 0;
#pragma omp simd reduction(+ : ax, ay, az)
    for (Eigen::Index q = 0; q < n; ++q) {
      const double rx = x.c[0][q] - x0x, ry = x.c[1][q] - x0y, rz = x.c[2][q] - x0z;
      const double r2 = rx * rx + ry * ry + rz * rz;
      const double ir = 1.0 / std::sqrt(r2);
      const double ir2 = ir * ir;
      const double ru =
          rx * (u[d].c[0][q] - u0x) + ry * (u[d].c[1][q] - u0y) + rz * (u[d].c[2][q] - u0z);
      const double rm = rx * m.c[0][q] + ry * m.c[1][q] + rz * m.c[2][q];
      const double s = -6.0 * ru * rm * ir * ir2 * ir2;
      ax += s * rx;
      ay += s * ry;
      az += s * rz;
    }
    out[d] = {ax, ay, az};
  }
#endif
}

inline Eigen::Vector3d stresslet_sum(Soa3 x, Soa3 m, Soa3 u, Eigen::Index n,
                                     const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
  const Soa3 us[1] = {u};
  const Eigen::Vector3d u0s[1] = {u0};
  Eigen::Vector3d out[1];
  stresslet_sums<1>(x, m, us, n, x0, u0s, out);
  return out[0];
}

}  // namespace vekta::stokes
