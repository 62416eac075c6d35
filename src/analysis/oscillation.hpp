#pragma once
// Periodic steady state of a cell in shear flow: period, phase lag, whole-period averages,
// the range of D_xy, tank-treading frequency, tumbling (docs/method.md §7, dissertation §6.3).
#include <string>
#include <vector>

#include "core/names.hpp"

namespace vekta::analysis {

/// Samples of one run, all the same length, t strictly increasing (nonuniform steps allowed).
struct ShapeSeries {
  std::vector<double> t, L, W, S, D, D_xy, phi_deg;
  /// Angle (rad) of a tracked material point about the centroid in the shear plane (xz),
  /// measured from x towards z; empty if not tracked.
  std::vector<double> marker_angle;
};

/// How a periodic state is confirmed (analyse_steady_state).
enum class SteadyTest {
  /// The Poincaré section at successive maxima of L: the shape (L, W, S, D_xy, Φ) at the last
  /// maximum agrees with the one a period earlier, and the period is half a membrane turn.
  /// One whole period after the transient suffices.
  section,
  /// Two successive whole-period means of D_xy agree, and so do the two periods: two periods.
  means,
};
inline constexpr auto kSteadyTestNames =
    names::table<SteadyTest>({{SteadyTest::section, "section"}, {SteadyTest::means, "means"}});
inline std::string to_string(SteadyTest t) {
  return std::string(names::name_of(kSteadyTestNames, t));
}

/// What the cell does over the analysed window (the names of Skotheim & Secomb 2007 and
/// Abkarian et al. 2007; Φ the inclination of the long axis in the shear plane):
/// - transient: not yet one whole period;
/// - steady: a stationary shape (L flat); in shear its membrane tank-treads around it, at
///   tank_treading_frequency (an initially spherical capsule);
/// - tank_treading: the shape oscillates with period Π (the erythrocyte's half membrane turn)
///   but its inclination stays within kSwingingAmplitudeDeg of its mean;
/// - swinging: tank-treading while Φ oscillates (half-amplitude kSwingingAmplitudeDeg or more)
///   without turning over, with period Π; near the tumbling transition the swing can reach
///   nearly ±90° and its mean can fall below 0 (reported in phi_mean_deg, phi_amplitude_deg);
/// - tumbling: the long axis turns over (Φ wraps through ±90°) without swinging back between
///   turns; period: a half turn;
/// - intermittent: turns over, and swings back (Φ rises by kSwingBackDeg or more) between turns;
///   period: from one turn-over to the next.
enum class Regime { transient, tank_treading, swinging, tumbling, intermittent, steady };
inline constexpr auto kRegimeNames = names::table<Regime>({{Regime::transient, "transient"},
                                                           {Regime::tank_treading, "tank_treading"},
                                                           {Regime::swinging, "swinging"},
                                                           {Regime::tumbling, "tumbling"},
                                                           {Regime::intermittent, "intermittent"},
                                                           {Regime::steady, "steady"}});
/// The half-amplitude of Φ from which a periodic tank-treading state counts as swinging.
inline constexpr double kSwingingAmplitudeDeg = 1.0;
/// How far Φ must rise between two turn-overs for the cell to have swung back (intermittent):
/// a tumbling cell's Φ only falls.
inline constexpr double kSwingBackDeg = 2.0;
inline std::string to_string(Regime r) {
  return std::string(names::name_of(kRegimeNames, r));
}

struct SteadyState {
  Regime regime = Regime::transient;
  bool converged = false;  // two successive whole-period means agree to tolerance
  double t_start = 0.0;    // start of the averaging window
  int periods = 0;         // whole periods found
  double period = 0.0;     // Π: between maxima of L a half membrane turn apart, usually
                           // successive ones (tumbling: a half turn of the long axis)
  double phase_lag = 0.0;  // time from a maximum of L to the next maximum of Φ, / Π
  double L_mean = 0, W_mean = 0, S_mean = 0, D_mean = 0, phi_mean_deg = 0, phi_amplitude_deg = 0;
  double D_xy_mean = 0, D_xy_min = 0, D_xy_max = 0, D_xy_range = 0;
  double D_xy_p05 = 0, D_xy_p95 = 0;   // time-weighted 5th and 95th percentiles over the window
  double tank_treading_frequency = 0;  // mean angular velocity of the material point, per 1/G
  /// What convergence was judged on: the largest change of the section state over the last
  /// period (section), or |difference| of the last two period means of D_xy (means).
  double mean_change = 0;
};

/// The numeric fields of SteadyState by name, in one table: the HDF5 group /steady, its reader
/// and the JSON summaries are written from it (besides regime, periods and converged).
struct SteadyField {
  const char* name;
  double SteadyState::*member;
};
inline constexpr SteadyField kSteadyFields[] = {
    {"D_xy_mean", &SteadyState::D_xy_mean},
    {"D_xy_range", &SteadyState::D_xy_range},
    {"D_xy_min", &SteadyState::D_xy_min},
    {"D_xy_max", &SteadyState::D_xy_max},
    {"D_xy_p05", &SteadyState::D_xy_p05},
    {"D_xy_p95", &SteadyState::D_xy_p95},
    {"L_mean", &SteadyState::L_mean},
    {"W_mean", &SteadyState::W_mean},
    {"S_mean", &SteadyState::S_mean},
    {"D_mean", &SteadyState::D_mean},
    {"phi_mean_deg", &SteadyState::phi_mean_deg},
    {"phi_amplitude_deg", &SteadyState::phi_amplitude_deg},
    {"period", &SteadyState::period},
    {"phase_lag", &SteadyState::phase_lag},
    {"tank_treading_frequency", &SteadyState::tank_treading_frequency},
    {"t_start", &SteadyState::t_start},
    {"mean_change", &SteadyState::mean_change},
};

/// Whole-period analysis of the latest part of `s`; the averages are over the last whole
/// period. `tolerance` is absolute: with SteadyTest::section, on the change of the section
/// state (L, W, S in the report unit, D_xy, Φ in radians) from one maximum of L to the one a
/// period later, and the period must be half a membrane turn (Π ω_tt / π within 2 % of 1) when a
/// material point is tracked (a period then spans up to 3 successive maxima of L, if they
/// differ), or else agree with the previous period to 10 %; with SteadyTest::means, on
/// the D_xy means of the last two periods, whose lengths must agree to 10 % (and Π ω_tt / π
/// within 20 % of 1). A signal whose L varies less than `flat_amplitude` over the last window is
/// treated as steady (no oscillation), with period 0, converged when the means of the last two
/// windows of length `flat_window` agree.
SteadyState analyse_steady_state(const ShapeSeries& s, double tolerance,
                                 SteadyTest test = SteadyTest::section,
                                 double flat_amplitude = 1e-6, double flat_window = 2.0);

/// The smallest oscillation of L, relative to L, that counts as one (below: a ripple).
inline constexpr double kMinOscillation = 1e-3;

/// Maxima of an oscillation y(t) with hysteresis: a maximum counts once y has fallen from it by
/// h = max(min_amplitude, range of y over the later half of the record / 3), after rising by h
/// from the previous minimum. Refined by a parabola through the neighbouring samples.
std::vector<double> oscillation_maxima(const std::vector<double>& t, const std::vector<double>& y,
                                       double min_amplitude);

/// Times of the local maxima of y(t), refined by a parabola through the neighbouring samples.
std::vector<double> local_maxima(const std::vector<double>& t, const std::vector<double>& y);

/// Time average of y over [a, b] by the trapezoidal rule on the samples (linear in between).
double time_average(const std::vector<double>& t, const std::vector<double>& y, double a, double b);

}  // namespace vekta::analysis
