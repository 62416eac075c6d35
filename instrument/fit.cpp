#include "instrument/fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "instrument/least_squares.hpp"
#include "instrument/units_conversion.hpp"

namespace vekta::instrument {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Fritsch-Butland slopes (as boost::math::interpolators::pchip): weighted harmonic mean of
/// neighbouring secants, zero at extrema; one-sided secants at the ends. Monotone data give a
/// monotone interpolant (Fritsch & Carlson 1980); second order in the node spacing.
std::vector<double> fritsch_butland_slopes(const std::vector<double>& x,
                                           const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> s(n);
  s[0] = (y[1] - y[0]) / (x[1] - x[0]);
  s[n - 1] = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double d0 = (y[k] - y[k - 1]) / h0, d1 = (y[k + 1] - y[k]) / h1;
    const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
    s[k] = (d0 * d1 <= 0.0) ? 0.0 : (w1 + w2) / (w1 / d0 + w2 / d1);
  }
  return s;
}

/// The node slopes of the C² cubic spline with not-a-knot ends (de Boor 1978, ch. IV): the
/// tridiagonal system h_k m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_{k-1} m_{k+1} =
/// 3 (h_k δ_{k-1} + h_{k-1} δ_k), closed by a continuous third derivative at x_1 and x_{n-2}.
/// Two points give the secant, three the parabola through them. Fourth order in the spacing.
std::vector<double> not_a_knot_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  const auto at = [](const std::vector<double>& v, Eigen::Index k) {
    return v[static_cast<std::size_t>(k)];
  };
  const auto h = [&](Eigen::Index k) { return at(x, k + 1) - at(x, k); };
  const auto delta = [&](Eigen::Index k) { return (at(y, k + 1) - at(y, k)) / h(k); };
  if (n == 2) return {delta(0), delta(0)};
  if (n == 3) {  // the parabola's slopes
    const double h0 = h(0), h1 = h(1), d0 = delta(0), d1 = delta(1);
    const double c = (d1 - d0) / (h0 + h1);  // its second derivative / 2
    return {d0 - c * h0, d0 + c * h0, d1 + c * h1};
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    A(k, k - 1) = h(k);
    A(k, k) = 2.0 * (h(k - 1) + h(k));
    A(k, k + 1) = h(k - 1);
    b(k) = 3.0 * (h(k) * delta(k - 1) + h(k - 1) * delta(k));
  }
  const double d = h(0) + h(1);
  A(0, 0) = h(1);
  A(0, 1) = d;
  b(0) = ((h(0) + 2.0 * d) * h(1) * delta(0) + h(0) * h(0) * delta(1)) / d;
  const double e = h(n - 3) + h(n - 2);
  A(n - 1, n - 2) = e;
  A(n - 1, n - 1) = h(n - 3);
  b(n - 1) =
      (h(n - 2) * h(n - 2) * delta(n - 3) + (2.0 * e + h(n - 2)) * h(n - 3) * delta(n - 2)) / e;
  const Eigen::VectorXd m = A.partialPivLu().solve(b);
  return {m.data(), m.data() + n};
}

/// Hyman's filter (Hyman 1983): each slope is clipped into the Fritsch-Carlson box
/// 0 <= m_k / δ <= 3 of both neighbouring secants δ, and set to zero where the secants change
/// sign. The cubic is then monotone on every interval where the data are; where the slopes
/// already lie in the box (smooth monotone data, finely enough sampled) it is left unchanged.
void hyman_filter(const std::vector<double>& x, const std::vector<double>& y,
                  std::vector<double>& m) {
  const std::size_t n = x.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double left = k > 0 ? (y[k] - y[k - 1]) / (x[k] - x[k - 1]) : 0.0;
    const double right = k + 1 < n ? (y[k + 1] - y[k]) / (x[k + 1] - x[k]) : 0.0;
    double sign = 0.0, limit = 0.0;
    if (k == 0 || k + 1 == n) {  // an end: its one secant
      const double secant = k == 0 ? right : left;
      sign = (secant > 0.0) - (secant < 0.0);
      limit = 3.0 * std::abs(secant);
    } else if (left * right > 0.0) {
      sign = left > 0.0 ? 1.0 : -1.0;
      limit = 3.0 * std::min(std::abs(left), std::abs(right));
    }
    m[k] = sign * std::clamp(sign * m[k], 0.0, limit);
  }
}

boost::math::interpolators::cubic_hermite<std::vector<double>> make_spline(
    const std::vector<double>& ca, const std::vector<double>& d, ModelInterpolant interpolant) {
  if (ca.size() < 2 || ca.size() != d.size())
    throw std::invalid_argument("model curve: need at least 2 (Ca, D_xy) points of equal count");
  std::vector<double> x(ca.size());
  for (std::size_t k = 0; k < ca.size(); ++k) {
    if (!(ca[k] > 0.0) || !std::isfinite(d[k]) || (k > 0 && !(ca[k] > ca[k - 1])))
      throw std::invalid_argument("model curve: Ca must be > 0 and strictly ascending, D finite");
    x[k] = std::log(ca[k]);
  }
  std::vector<double> s;
  if (interpolant == ModelInterpolant::spline) {
    s = not_a_knot_slopes(x, d);
    hyman_filter(x, d, s);
  } else {
    s = fritsch_butland_slopes(x, d);
  }
  std::vector<double> y = d;
  return {std::move(x), std::move(y), std::move(s)};
}

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

ModelCurve::ModelCurve(std::vector<double> capillary_number, std::vector<double> D_xy,
                       std::string source, ModelInterpolant interpolant)
    : ca_(std::move(capillary_number)),
      d_(std::move(D_xy)),
      source_(std::move(source)),
      interpolant_(interpolant),
      spline_(make_spline(ca_, d_, interpolant)) {
  increasing_ = std::adjacent_find(d_.begin(), d_.end(), std::greater_equal<>()) == d_.end();
}

double ModelCurve::operator()(double capillary_number) const {
  if (!(capillary_number >= Ca_min() && capillary_number <= Ca_max()))
    throw std::domain_error("Ca = " + number_text(capillary_number) + " outside the model curve");
  return spline_(std::log(capillary_number));
}

std::optional<double> ModelCurve::inverse(double D_xy) const {
  if (!increasing_) throw std::logic_error("model curve " + source_ + " is not increasing");
  if (D_xy < d_.front() || D_xy > d_.back()) return std::nullopt;
  const auto f = [&](double x) { return spline_(x) - D_xy; };
  return std::exp(solve_on(f, std::log(Ca_min()), std::log(Ca_max())));
}

namespace {

/// The objective of the fit as a function of g = log G_s [log µN/m].
class LeastSquares {
 public:
  LeastSquares(const MeasuredCurve& curve, const ModelCurve& model, double length_um)
      : curve_(curve), model_(model), length_um_(length_um) {}

  double model_at(const CurvePoint& p, double g) const {
    const double ca = capillary_number(p.shear_stress_Pa, std::exp(g), length_um_);
    // The admissible range guarantees Ca inside; clamp the round-off at its ends.
    return model_(std::clamp(ca, model_.Ca_min(), model_.Ca_max()));
  }
  /// χ² = Σ (EI_i - D_i)²/sd_i² with SDs, S = Σ (EI_i - D_i)² without.
  double operator()(double g) const {
    double sum = 0.0;
    for (const CurvePoint& p : curve_.points) {
      const double r = p.EI - model_at(p, g);
      sum += p.EI_sd ? r * r / (*p.EI_sd * *p.EI_sd) : r * r;
    }
    return sum;
  }

 private:
  const MeasuredCurve& curve_;
  const ModelCurve& model_;
  double length_um_;
};

/// [log G_lo, log G_hi]: every stress maps inside [Ca_min, Ca_max]; InputError if empty.
std::pair<double, double> admissible_log_range(const MeasuredCurve& curve, const ModelCurve& model,
                                               double length_um) {
  const auto [lo, hi] = std::minmax_element(curve.points.begin(), curve.points.end(),
                                            [](const CurvePoint& a, const CurvePoint& b) {
                                              return a.shear_stress_Pa < b.shear_stress_Pa;
                                            });
  const double g_lo =
      std::log(shear_modulus_uN_per_m(hi->shear_stress_Pa, model.Ca_max(), length_um));
  const double g_hi =
      std::log(shear_modulus_uN_per_m(lo->shear_stress_Pa, model.Ca_min(), length_um));
  if (g_lo <= g_hi) return {g_lo, g_hi};
  // No G_s fits: with the lowest stress at Ca_min, name the first point beyond Ca_max.
  for (const CurvePoint& p : curve.points) {
    const double ca = capillary_number(p.shear_stress_Pa, std::exp(g_hi), length_um);
    if (ca > model.Ca_max())
      throw InputError(
          curve.source_path, "line " + std::to_string(p.line) + ", column shear_stress_Pa",
          number_text(p.shear_stress_Pa),
          "outside the model's range: the stresses span a factor " +
              number_text(hi->shear_stress_Pa / lo->shear_stress_Pa) + ", the model " +
              model.source() + " covers Ca " + number_text(model.Ca_min()) + " to " +
              number_text(model.Ca_max()) + " (a factor " +
              number_text(model.Ca_max() / model.Ca_min()) +
              "); with the lowest stress at Ca_min this point is at Ca = " + number_text(ca) +
              " (extend the sweep or drop the point)");
  }
  throw std::logic_error("admissible_log_range: no point outside");  // unreachable
}

std::vector<PointResidual> residuals_at(const MeasuredCurve& curve, const LeastSquares& f, double g,
                                        double length_um, double sigma_hat) {
  std::vector<PointResidual> out;
  for (const CurvePoint& p : curve.points) {
    PointResidual r;
    r.line = p.line;
    r.shear_stress_Pa = p.shear_stress_Pa;
    r.capillary_number = capillary_number(p.shear_stress_Pa, std::exp(g), length_um);
    r.EI = p.EI;
    r.D_model = f.model_at(p, g);
    r.residual = r.EI - r.D_model;
    r.normalised = r.residual / (p.EI_sd ? *p.EI_sd : sigma_hat);
    out.push_back(r);
  }
  return out;
}

}  // namespace

FitResult fit_shear_modulus(const MeasuredCurve& curve, const ModelCurve& model, double length_um,
                            double confidence) {
  const int n = static_cast<int>(curve.points.size());
  if (!curve.has_sd() && n < 2)
    throw InputError(curve.source_path, "(file)", "", "a fit without EI_sd needs >= 2 points");
  const auto [g_lo, g_hi] = admissible_log_range(curve, model, length_um);
  const LeastSquares f(curve, model, length_um);
  const auto [g_hat, f_min] = scan_then_brent(f, g_lo, g_hi);

  FitResult fit;
  fit.confidence = confidence;
  fit.weighted = curve.has_sd();
  fit.objective = f_min;
  fit.degrees_of_freedom = n - 1;
  fit.G_s_uN_per_m = std::exp(g_hat);
  fit.range_low_uN_per_m = std::exp(g_lo);
  fit.range_high_uN_per_m = std::exp(g_hi);
  const double threshold = objective_threshold(f_min, fit.weighted, n, 1, confidence);
  fit.ci_low_uN_per_m = std::exp(interval_end(f, threshold, g_hat, g_lo, fit.ci_low_at_range_end));
  fit.ci_high_uN_per_m =
      std::exp(interval_end(f, threshold, g_hat, g_hi, fit.ci_high_at_range_end));
  double ss = 0.0;
  for (const CurvePoint& p : curve.points) {
    const double r = p.EI - f.model_at(p, g_hat);
    ss += r * r;
  }
  fit.sigma_hat = n > 1 ? std::sqrt(ss / (n - 1)) : kNaN;
  fit.reduced_chi2 = fit.weighted && n > 1 ? f_min / (n - 1) : kNaN;
  fit.residuals = residuals_at(curve, f, g_hat, length_um, fit.sigma_hat);
  return fit;
}

std::vector<std::optional<double>> fitted_curve(const FitResult& fit, const ModelCurve& model,
                                                double length_um,
                                                const std::vector<double>& shear_stress_Pa) {
  std::vector<std::optional<double>> out;
  for (const double s : shear_stress_Pa) {
    const double ca = capillary_number(s, fit.G_s_uN_per_m, length_um);
    if (ca >= model.Ca_min() && ca <= model.Ca_max())
      out.emplace_back(model(ca));
    else
      out.emplace_back(std::nullopt);
  }
  return out;
}

namespace {

/// G_s = l σ / Ca(D); an EI beyond the model's D range is clipped to the G_s of its end.
double inverted_G_s(const ModelCurve& model, double D, double stress_Pa, double length_um,
                    bool& clipped) {
  const std::optional<double> ca = model.inverse(D);
  clipped = !ca;
  const double end = D > model.D_xy_values().back() ? model.Ca_max() : model.Ca_min();
  return shear_modulus_uN_per_m(stress_Pa, ca ? *ca : end, length_um);
}

}  // namespace

std::vector<PointInversion> invert_per_point(const MeasuredCurve& curve, const ModelCurve& model,
                                             double length_um, double confidence) {
  if (!model.increasing())
    throw InputError(model.source(), "D_xy", "",
                     "per-point inversion needs an increasing D_xy(Ca)");
  const double z = quantile(boost::math::normal(), 0.5 * (1.0 + confidence));
  std::vector<PointInversion> out;
  for (const CurvePoint& p : curve.points) {
    PointInversion q{p.line, p.shear_stress_Pa, p.EI, false, kNaN, kNaN, kNaN, kNaN, false, false};
    if (const std::optional<double> ca = model.inverse(p.EI)) {
      q.inside = true;
      q.capillary_number = *ca;
      q.G_s_uN_per_m = shear_modulus_uN_per_m(p.shear_stress_Pa, *ca, length_um);
      if (p.EI_sd) {  // larger EI -> larger Ca -> smaller G_s
        q.low_uN_per_m =
            inverted_G_s(model, p.EI + z * *p.EI_sd, p.shear_stress_Pa, length_um, q.low_clipped);
        q.high_uN_per_m =
            inverted_G_s(model, p.EI - z * *p.EI_sd, p.shear_stress_Pa, length_um, q.high_clipped);
      }
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace vekta::instrument
