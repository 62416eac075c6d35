#include "analysis/oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace vekta::analysis {
namespace {

/// Linear interpolation of y at time x (t ascending, x within range).
double interp(const std::vector<double>& t, const std::vector<double>& y, double x) {
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const size_t k = static_cast<size_t>(it - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return (1.0 - w) * y[k - 1] + w * y[k];
}

/// Min, max and time-weighted percentiles of y over [a, b] (samples plus the two ends).
struct WindowStats {
  double min, max, p05, p95;
};
WindowStats window_stats(const std::vector<double>& t, const std::vector<double>& y, double a,
                         double b) {
  std::vector<std::pair<double, double>> vw;  // (value, weight)
  std::vector<double> tt{a}, yy{interp(t, y, a)};
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] > a && t[k] < b) {
      tt.push_back(t[k]);
      yy.push_back(y[k]);
    }
  tt.push_back(b);
  yy.push_back(interp(t, y, b));
  for (size_t k = 0; k + 1 < tt.size(); ++k)
    vw.emplace_back(0.5 * (yy[k] + yy[k + 1]), tt[k + 1] - tt[k]);
  std::sort(vw.begin(), vw.end());
  double total = 0;
  for (const auto& p : vw) total += p.second;
  auto quantile = [&](double q) {
    double acc = 0;
    for (const auto& p : vw) {
      acc += p.second;
      if (acc >= q * total) return p.first;
    }
    return vw.back().first;
  };
  return {*std::min_element(yy.begin(), yy.end()), *std::max_element(yy.begin(), yy.end()),
          quantile(0.05), quantile(0.95)};
}

/// Times at which phi (folded into (-90, 90]) wraps from about -90 to about +90: one half
/// turn of the long axis, the signature of tumbling in u = (z, 0, 0) (rotation towards -Φ).
std::vector<double> wrap_times(const std::vector<double>& t, const std::vector<double>& phi) {
  std::vector<double> w;
  for (size_t k = 1; k < phi.size(); ++k)
    if (phi[k] - phi[k - 1] > 150.0) w.push_back(0.5 * (t[k] + t[k - 1]));
  return w;
}

/// Φ unwrapped through its half turns: continuous, falling by 180° per turn-over.
std::vector<double> unwrapped_inclination(const std::vector<double>& phi) {
  std::vector<double> theta = phi;
  for (size_t k = 1; k < phi.size(); ++k) {
    const double d = phi[k] - phi[k - 1];
    theta[k] = theta[k - 1] + d - 180.0 * std::round(d / 180.0);
  }
  return theta;
}

/// Whether the unwrapped inclination rises by kSwingBackDeg or more anywhere in [a, b] (above
/// its running minimum): the cell swings back, which a tumbling cell never does.
bool swings_back(const std::vector<double>& t, const std::vector<double>& theta, double a,
                 double b) {
  double lowest = INFINITY;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < a || t[k] > b) continue;
    lowest = std::min(lowest, theta[k]);
    if (theta[k] - lowest >= kSwingBackDeg) return true;
  }
  return false;
}

/// The tracked material point's angle, unwrapped (continuous); empty if not tracked.
std::vector<double> unwrapped_marker(const ShapeSeries& s) {
  if (s.marker_angle.size() != s.t.size()) return {};
  std::vector<double> ang = s.marker_angle;
  for (size_t k = 1; k < ang.size(); ++k) {
    double d = ang[k] - ang[k - 1];
    d -= 2.0 * std::numbers::pi * std::round(d / (2.0 * std::numbers::pi));
    ang[k] = ang[k - 1] + d;
  }
  return ang;
}

/// The mean angular speed of the material point over [a, b] (marker: unwrapped_marker(s)).
double marker_rate(const ShapeSeries& s, const std::vector<double>& marker, double a, double b) {
  return std::abs(interp(s.t, marker, b) - interp(s.t, marker, a)) / (b - a);
}

void fill_window_means(const ShapeSeries& s, double a, double b, SteadyState& r) {
  r.L_mean = time_average(s.t, s.L, a, b);
  r.W_mean = time_average(s.t, s.W, a, b);
  r.S_mean = time_average(s.t, s.S, a, b);
  r.D_mean = time_average(s.t, s.D, a, b);
  r.D_xy_mean = time_average(s.t, s.D_xy, a, b);
  r.phi_mean_deg = time_average(s.t, s.phi_deg, a, b);
  const WindowStats dxy = window_stats(s.t, s.D_xy, a, b);
  r.D_xy_min = dxy.min;
  r.D_xy_max = dxy.max;
  r.D_xy_range = dxy.max - dxy.min;
  r.D_xy_p05 = dxy.p05;
  r.D_xy_p95 = dxy.p95;
  const WindowStats phi = window_stats(s.t, s.phi_deg, a, b);
  r.phi_amplitude_deg = 0.5 * (phi.max - phi.min);
  r.t_start = a;
  if (s.marker_angle.size() == s.t.size())
    r.tank_treading_frequency = marker_rate(s, unwrapped_marker(s), a, b);
}

}  // namespace

double time_average(const std::vector<double>& t, const std::vector<double>& y, double a,
                    double b) {
  if (!(b > a)) throw std::invalid_argument("time_average: empty window");
  double sum = 0.0, prev_t = a, prev_y = interp(t, y, a);
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] <= a) continue;
    const double tk = std::min(t[k], b), yk = t[k] <= b ? y[k] : interp(t, y, b);
    sum += 0.5 * (prev_y + yk) * (tk - prev_t);
    prev_t = tk;
    prev_y = yk;
    if (t[k] >= b) break;
  }
  return sum / (b - a);
}

std::vector<double> local_maxima(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> m;
  for (size_t k = 1; k + 1 < y.size(); ++k) {
    if (!(y[k] > y[k - 1] && y[k] >= y[k + 1])) continue;
    // Vertex of the parabola through (t[k-1], y[k-1]), (t[k], y[k]), (t[k+1], y[k+1]).
    const double t0 = t[k - 1] - t[k], t2 = t[k + 1] - t[k];
    const double d0 = y[k - 1] - y[k], d2 = y[k + 1] - y[k];
    const double den = t0 * t2 * (t0 - t2);
    const double a = (d0 * t2 - d2 * t0) / den;  // y - y_k = a τ² + b τ
    const double b = (d2 * t0 * t0 - d0 * t2 * t2) / den;
    m.push_back(a < 0.0 ? t[k] - b / (2.0 * a) : t[k]);
  }
  return m;
}

std::vector<double> oscillation_maxima(const std::vector<double>& t, const std::vector<double>& y,
                                       double min_amplitude) {
  // Hysteresis h: a third of the range of y over the later half of the record, at least
  // min_amplitude. A maximum counts once y has risen by h since the last minimum and then
  // fallen by h from it: ripples smaller than h (a Ca step, a bump on the way down) are not
  // maxima, and neither is a rise still under way at the end of the record.
  const double t_half = 0.5 * (t.front() + t.back());
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_half) {
      lo = std::min(lo, y[k]);
      hi = std::max(hi, y[k]);
    }
  const double h = std::max(min_amplitude, (hi - lo) / 3.0);
  std::vector<double> m;
  bool rising = false;  // armed: y has risen by h since the last minimum
  size_t k_max = 0, k_min = 0;
  for (size_t k = 1; k < y.size(); ++k) {
    if (rising) {
      if (y[k] > y[k_max]) k_max = k;
      if (y[k] < y[k_max] - h) {
        // Refine by the parabola through the confirmed maximum and its neighbours.
        const size_t c = std::clamp<size_t>(k_max, 1, y.size() - 2);
        const std::vector<double> tt{t[c - 1], t[c], t[c + 1]}, yy{y[c - 1], y[c], y[c + 1]};
        const std::vector<double> vertex = local_maxima(tt, yy);
        m.push_back(vertex.empty() ? t[k_max] : vertex.front());
        rising = false;
        k_min = k;
      }
    } else {
      if (y[k] < y[k_min]) k_min = k;
      if (y[k] > y[k_min] + h) {
        rising = true;
        k_max = k;
      }
    }
  }
  return m;
}

SteadyState analyse_steady_state(const ShapeSeries& s, double tolerance, SteadyTest test,
                                 double flat_amplitude, double flat_window) {
  SteadyState r;
  if (s.t.size() < 5) return r;
  const std::vector<double> wraps = wrap_times(s.t, s.phi_deg);
  const double t_end = s.t.back();
  // Still turning over: the last turn-over is within one and a half of the last cycle of the end.
  const bool turning =
      wraps.size() >= 3 && t_end - wraps.back() <= 1.5 * (wraps.back() - wraps[wraps.size() - 2]);
  if (turning) {  // tumbling or intermittent: average from one turn-over to the next
    const size_t n = wraps.size();
    const bool swung =
        swings_back(s.t, unwrapped_inclination(s.phi_deg), wraps[n - 3], wraps[n - 1]);
    r.regime = swung ? Regime::intermittent : Regime::tumbling;
    r.period = wraps[n - 1] - wraps[n - 2];
    r.periods = static_cast<int>(n - 1);
    fill_window_means(s, wraps[n - 2], wraps[n - 1], r);
    const double prev = time_average(s.t, s.D_xy, wraps[n - 3], wraps[n - 2]);
    r.mean_change = std::abs(r.D_xy_mean - prev);
    r.converged = r.mean_change <= tolerance;
    return r;
  }
  // Flat signal: a steady tank-treading shape (e.g. an initially spherical capsule).
  if (t_end - s.t.front() >= 2.0 * flat_window) {
    const WindowStats w = window_stats(s.t, s.L, t_end - flat_window, t_end);
    if (w.max - w.min < flat_amplitude) {
      r.regime = Regime::steady;
      fill_window_means(s, t_end - flat_window, t_end, r);
      const double prev = time_average(s.t, s.D_xy, t_end - 2.0 * flat_window, t_end - flat_window);
      r.mean_change = std::abs(r.D_xy_mean - prev);
      r.converged = r.mean_change <= tolerance;
      return r;
    }
  }
  const double L_scale = *std::max_element(s.L.begin(), s.L.end());
  const std::vector<double> peaks = oscillation_maxima(s.t, s.L, kMinOscillation * L_scale);
  const size_t n = peaks.size();
  if (!wraps.empty() && wraps.back() >= 0.5 * (s.t.front() + t_end)) {
    // Turn-overs, the latest in the later half of the record, too few or too long ago to be a
    // cycle: a tumbling or intermittent cell whose cycle is not yet resolved, or one that has
    // stopped turning over and not yet settled. A turn-over in the start-up transient falls out
    // of the later half as the record grows.
    const bool swung = swings_back(s.t, unwrapped_inclination(s.phi_deg), wraps.front(), t_end);
    r.regime = swung ? Regime::intermittent : Regime::tumbling;
    r.periods = static_cast<int>(wraps.size() - 1);
    r.period = wraps.size() >= 2 ? wraps[1] - wraps[0] : 0.0;
    return r;
  }
  if (n < (test == SteadyTest::section ? 2u : 3u)) return r;  // not yet a whole period (two)
  // The state at the maxima of L, and its largest change between the maxima a and b: the
  // Poincaré map at the maxima of L (L, W, S, D_xy, Φ in radians).
  const double to_rad = std::numbers::pi / 180.0;
  const auto section_change = [&](double a, double b) {
    double change = 0.0;
    for (const auto* y : {&s.L, &s.W, &s.S, &s.D_xy})
      change = std::max(change, std::abs(interp(s.t, *y, b) - interp(s.t, *y, a)));
    return std::max(change,
                    to_rad * std::abs(interp(s.t, s.phi_deg, b) - interp(s.t, s.phi_deg, a)));
  };
  // A tank-treading cell's shape repeats every half turn of its membrane (its shape memory is
  // symmetric under a half turn): Π ω_tt = π, to 1e-3 in the converged runs. A shorter
  // oscillation (a fast mode after a stress step, 0.19 against 2.3 at Ca = 35) is a transient.
  // The half turn usually holds one maximum of L; a swinging cell at low Ca can pass through two
  // unequal ones (the normal cell with bending at Ca 0.2: L 1.1993 and 1.1896, 2.8 and 6.5
  // apart, docs/validation.md). With a tracked material point the period is therefore the
  // smallest number m <= kMaxMaximaPerPeriod of successive maxima that spans a half turn (to 2 %),
  // taking m > 1 only when successive maxima differ (their section change exceeds the
  // tolerance), so that m equal maxima of a fast mode are not joined into one period.
  constexpr size_t kMaxMaximaPerPeriod = 3;
  const std::vector<double> marker = unwrapped_marker(s);
  const bool tracked = !marker.empty();
  const auto half_turns = [&](size_t m) {  // Π ω_tt / π over the last m maxima
    const double a = peaks[n - 1 - m], b = peaks[n - 1];
    return (b - a) * marker_rate(s, marker, a, b) / std::numbers::pi;
  };
  size_t m = 1;
  if (tracked && std::abs(half_turns(1) - 1.0) > 0.02 &&
      section_change(peaks[n - 2], peaks[n - 1]) > tolerance) {
    for (size_t k = 2; k <= kMaxMaximaPerPeriod; ++k) {
      if (n < (test == SteadyTest::section ? k + 1 : 2 * k + 1)) break;  // too few maxima
      if (std::abs(half_turns(k) - 1.0) <= 0.02) {
        m = k;
        break;
      }
    }
  }
  r.periods = static_cast<int>((n - 1) / m);
  r.period = peaks[n - 1] - peaks[n - 1 - m];
  fill_window_means(s, peaks[n - 1 - m], peaks[n - 1], r);
  r.regime =
      r.phi_amplitude_deg >= kSwingingAmplitudeDeg ? Regime::swinging : Regime::tank_treading;
  const double turns = r.period * r.tank_treading_frequency / std::numbers::pi;
  const bool periods_agree =
      n >= 2 * m + 1 &&
      std::abs(r.period - (peaks[n - 1 - m] - peaks[n - 1 - 2 * m])) <= 0.1 * r.period;
  if (test == SteadyTest::section) {
    // A settled orbit returns to the same shape.
    r.mean_change = section_change(peaks[n - 1 - m], peaks[n - 1]);
    r.converged =
        r.mean_change <= tolerance && (tracked ? std::abs(turns - 1.0) <= 0.02 : periods_agree);
  } else {
    const double prev = time_average(s.t, s.D_xy, peaks[n - 1 - 2 * m], peaks[n - 1 - m]);
    r.mean_change = std::abs(r.D_xy_mean - prev);
    // Converged: the last two period means agree, and so do the periods (to 10 %), so that a
    // transient whose maxima happen to give close means does not pass.
    r.converged =
        r.mean_change <= tolerance && periods_agree && (!tracked || std::abs(turns - 1.0) <= 0.2);
  }
  // Phase lag: from the last complete period's L maximum to the next maximum of Φ.
  const std::vector<double> phi_peaks = local_maxima(s.t, s.phi_deg);
  for (double tp : phi_peaks)
    if (tp >= peaks[n - 1 - m]) {
      r.phase_lag = std::fmod(tp - peaks[n - 1 - m], r.period) / r.period;
      break;
    }
  return r;
}

}  // namespace vekta::analysis
