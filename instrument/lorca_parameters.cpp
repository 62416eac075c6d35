#include "instrument/lorca_parameters.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "core/errors.hpp"
#include "instrument/least_squares.hpp"

namespace vekta::instrument {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
/// SS½ is searched over [σ_min / kSearchFactor, kSearchFactor σ_max].
constexpr double kSearchFactor = 1000.0;
/// Scan intervals of the inner minimisations over log SS½ that profile out a parameter.
constexpr int kInnerScan = 150;
/// The profile of EI_max or of SS½/EI_max is followed to a factor exp(kProfileReach) either side.
constexpr double kProfileReach = 4.0;

struct Point {
  double stress_Pa, EI, weight;  // weight 1/sd² (weighted) or 1
};

std::vector<Point> usable_points(const MeasuredCurve& curve, std::vector<int>& excluded) {
  std::vector<Point> pts;
  for (const CurvePoint& p : curve.points) {
    if (!(p.EI > 0.0)) {
      excluded.push_back(p.line);
      continue;
    }
    pts.push_back({p.shear_stress_Pa, p.EI, p.EI_sd ? 1.0 / (*p.EI_sd * *p.EI_sd) : 1.0});
  }
  if (pts.size() < 2)
    throw InputError(curve.source_path, "EI", std::to_string(pts.size()) + " points with EI > 0",
                     "EI_max and SS½ need at least 2 points with EI > 0");
  return pts;
}

double residual_sd(const std::vector<Point>& pts, double EI_max, double SS_half_Pa) {
  if (pts.size() < 3) return kNaN;
  double ss = 0.0;
  for (const Point& p : pts) {
    const double r = p.EI - lineweaver_burk_EI(p.stress_Pa, EI_max, SS_half_Pa);
    ss += r * r;
  }
  return std::sqrt(ss / static_cast<double>(pts.size() - 2));
}

/// {ρ: (b - ρ a)² <= t² Var(b - ρ a)}, the interval of ρ = b/a [Fieller1954]; unbounded unless a
/// is significantly non-zero (a² > t² Var a).
std::pair<double, double> fieller(double a, double b, double v_aa, double v_ab, double v_bb,
                                  double t) {
  const double A = a * a - t * t * v_aa, B = a * b - t * t * v_ab, C = b * b - t * t * v_bb;
  if (!(A > 0.0)) return {-kInf, kInf};
  const double root = std::sqrt(std::max(B * B - A * C, 0.0));
  return {(B - root) / A, (B + root) / A};
}

/// 1/EI = a + b/σ by ordinary least squares: EI_max = 1/a, SS½ = b/a, SS½/EI_max = b.
LineweaverBurkFit linear_form(const std::vector<Point>& pts, double confidence) {
  const double n = static_cast<double>(pts.size());
  double mx = 0.0, my = 0.0;
  for (const Point& p : pts) mx += 1.0 / p.stress_Pa / n, my += 1.0 / p.EI / n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (const Point& p : pts) {
    const double dx = 1.0 / p.stress_Pa - mx, dy = 1.0 / p.EI - my;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  const double b = sxy / sxx, a = my - b * mx;
  LineweaverBurkFit f;
  f.points = static_cast<int>(pts.size());
  f.EI_max.value = 1.0 / a;
  f.SS_half_Pa.value = b / a;
  f.SS_half_over_EI_max_Pa.value = b;
  f.r_squared = sxy * sxy / (sxx * syy);
  f.residual_sd = residual_sd(pts, f.EI_max.value, f.SS_half_Pa.value);
  if (pts.size() < 3) return f;                                // an exact line: no interval
  const double s2 = std::max(syy - b * sxy, 0.0) / (n - 2.0);  // residual variance of 1/EI
  const double v_bb = s2 / sxx, v_aa = s2 * (1.0 / n + mx * mx / sxx), v_ab = -mx * s2 / sxx;
  const double t = quantile(boost::math::students_t(n - 2.0), 0.5 * (1.0 + confidence));
  const double a_lo = a - t * std::sqrt(v_aa), a_hi = a + t * std::sqrt(v_aa);
  f.EI_max.low = a_hi > 0.0 ? 1.0 / a_hi : kNaN;
  f.EI_max.high = a_lo > 0.0 ? 1.0 / a_lo : kInf;
  std::tie(f.SS_half_Pa.low, f.SS_half_Pa.high) = fieller(a, b, v_aa, v_ab, v_bb, t);
  f.SS_half_over_EI_max_Pa.low = b - t * std::sqrt(v_bb);
  f.SS_half_over_EI_max_Pa.high = b + t * std::sqrt(v_bb);
  return f;
}

/// The weighted least-squares objective S(EI_max, SS½) = Σ w (EI - EI_max g)², g = σ/(SS½ + σ),
/// with its minimum over EI_max for a given SS½ in closed form (the model is linear in EI_max:
/// variable projection [GolubPereyra1973]).
class LbObjective {
 public:
  explicit LbObjective(std::vector<Point> pts) : pts_(std::move(pts)) {
    const auto [lo, hi] = std::minmax_element(
        pts_.begin(), pts_.end(),
        [](const Point& p, const Point& q) { return p.stress_Pa < q.stress_Pa; });
    u_lo_ = std::log(lo->stress_Pa / kSearchFactor);
    u_hi_ = std::log(hi->stress_Pa * kSearchFactor);
  }
  double u_lo() const { return u_lo_; }  // search range of u = log SS½
  double u_hi() const { return u_hi_; }
  double S(double EI_max, double SS_half) const {
    double s = 0.0;
    for (const Point& p : pts_) {
      const double r = p.EI - lineweaver_burk_EI(p.stress_Pa, EI_max, SS_half);
      s += p.weight * r * r;
    }
    return s;
  }
  /// argmin over EI_max of S at this SS½: Σ w g EI / Σ w g².
  double EI_max_at(double SS_half) const {
    double num = 0.0, den = 0.0;
    for (const Point& p : pts_) {
      const double g = p.stress_Pa / (SS_half + p.stress_Pa);
      num += p.weight * g * p.EI, den += p.weight * g * g;
    }
    return num / den;
  }
  /// The profile objective of u = log SS½.
  double profile_SS_half(double u) const { return S(EI_max_at(std::exp(u)), std::exp(u)); }
  /// The profile of v = log EI_max: min over u of S(e^v, e^u).
  double profile_EI_max(double v) const {
    const auto f = [&](double u) { return S(std::exp(v), std::exp(u)); };
    return scan_then_brent(f, u_lo_, u_hi_, kInnerScan).second;
  }
  /// The profile of w = log(SS½/EI_max): min over u of S(e^u / e^w, e^u).
  double profile_ratio(double w) const {
    const auto f = [&](double u) { return S(std::exp(u - w), std::exp(u)); };
    return scan_then_brent(f, u_lo_, u_hi_, kInnerScan).second;
  }
  int n() const { return static_cast<int>(pts_.size()); }
  const std::vector<Point>& points() const { return pts_; }

 private:
  std::vector<Point> pts_;
  double u_lo_ = 0.0, u_hi_ = 0.0;
};

/// {x: profile(x) <= threshold} about x_hat within [lo, hi], in exp(x); an end still below the
/// threshold at the range's end is unbounded (-inf or +inf).
template <class F>
Estimate profile_interval(F profile, double x_hat, double lo, double hi, double threshold) {
  if (!(profile(x_hat) < threshold))
    return {std::exp(x_hat), std::exp(x_hat), std::exp(x_hat)};  // S_min = 0
  bool at_lo = false, at_hi = false;
  const double a = interval_end(profile, threshold, x_hat, lo, at_lo);
  const double b = interval_end(profile, threshold, x_hat, hi, at_hi);
  return {std::exp(x_hat), at_lo ? -kInf : std::exp(a), at_hi ? kInf : std::exp(b)};
}

LineweaverBurkFit nonlinear_form(const std::vector<Point>& pts, bool weighted, double confidence) {
  const LbObjective obj(pts);
  const auto profile_u = [&](double u) { return obj.profile_SS_half(u); };
  const auto [u_hat, s_min] = scan_then_brent(profile_u, obj.u_lo(), obj.u_hi());
  const double K = std::exp(u_hat), E = obj.EI_max_at(K);
  LineweaverBurkFit f;
  f.points = obj.n();
  f.weighted = weighted;
  f.at_search_end = u_hat - obj.u_lo() < 1e-6 || obj.u_hi() - u_hat < 1e-6;
  f.EI_max.value = E;
  f.SS_half_Pa.value = K;
  f.SS_half_over_EI_max_Pa.value = K / E;
  f.residual_sd = residual_sd(pts, E, K);
  if (weighted && obj.n() > 2) f.reduced_chi2 = s_min / (obj.n() - 2);
  if (obj.n() <= 2 || !(E > 0.0)) return f;  // no degrees of freedom, or not a rising curve
  // The weights are relative and the scale comes from the residuals (the F form) even with
  // SDs: the LB form describes the curve's shape, it is not a model of the cells, and its
  // misfit (reduced χ² 11.6 on the LoRRca curve, docs/validation.md §K) would make a
  // Δχ² = 3.84 interval far too narrow.
  const double threshold = objective_threshold(s_min, false, obj.n(), 2, confidence);
  f.SS_half_Pa = profile_interval(profile_u, u_hat, obj.u_lo(), obj.u_hi(), threshold);
  const double v = std::log(E), w = std::log(K / E);
  f.EI_max = profile_interval([&](double x) { return obj.profile_EI_max(x); }, v, v - kProfileReach,
                              v + kProfileReach, threshold);
  f.SS_half_over_EI_max_Pa = profile_interval([&](double x) { return obj.profile_ratio(x); }, w,
                                              w - kProfileReach, w + kProfileReach, threshold);
  return f;
}

}  // namespace

double lineweaver_burk_EI(double shear_stress_Pa, double EI_max, double SS_half_Pa) {
  return EI_max * shear_stress_Pa / (SS_half_Pa + shear_stress_Pa);
}

LorcaParameters fit_lorca_parameters(const MeasuredCurve& curve, double confidence) {
  LorcaParameters out;
  out.confidence = confidence;
  const std::vector<Point> pts = usable_points(curve, out.excluded_lines);
  out.linear = linear_form(pts, confidence);
  out.nonlinear = nonlinear_form(pts, curve.has_sd(), confidence);
  return out;
}

}  // namespace vekta::instrument
