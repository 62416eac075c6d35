// The time loop of Simulation: step, smooth, control, record, checkpoint.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <utility>

#include <omp.h>

#include "core/errors.hpp"
#include "dynamics/run_file.hpp"
#include "dynamics/simulation.hpp"
#include "io/h5file.hpp"

namespace vekta::dynamics {
namespace {

using Clock = std::chrono::steady_clock;

std::string format_duration(double seconds) {
  char buf[32];
  const long s = static_cast<long>(seconds);
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

/// Progress with an ETA on stderr, at most every two seconds.
class Progress {
 public:
  Progress(bool quiet, double t0, double t_end) : quiet_(quiet), t0_(t0), t_end_(t_end) {}
  void update(const StepRecord& r, long step) {
    const auto now = Clock::now();
    if (quiet_ || now - last_ < std::chrono::seconds(2)) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - start_).count();
    const double frac = (r.t - t0_) / std::max(t_end_ - t0_, 1e-300);
    const double eta = frac > 0 ? el * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr,
                 "\r  t = %.4g / %.4g (%3.0f%%)  step %ld  dt %.2e  D %.4f  GMRES %.0f  ETA %s   ",
                 r.t, t_end_, 100.0 * frac, step, r.dt, r.D, r.gmres_iterations,
                 format_duration(eta).c_str());
    std::fflush(stderr);
    printed_ = true;
  }
  void finish() {
    if (printed_) std::fprintf(stderr, "\n");
  }

 private:
  bool quiet_;
  double t0_, t_end_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
  bool printed_ = false;
};

/// The records of /timeseries, for the steady-state analysis of a resumed run.
std::vector<StepRecord> read_records(const io::H5File& h5) {
  std::vector<std::vector<double>> cols;
  for (const std::string& n : step_record_names()) {
    cols.push_back(h5.exists("/timeseries/" + n) ? h5.read_doubles("/timeseries/" + n)
                                                 : std::vector<double>());
  }
  std::vector<StepRecord> out;
  for (size_t k = 0; k < cols[0].size(); ++k) {
    std::vector<double> v;
    for (const auto& c : cols) v.push_back(k < c.size() ? c[k] : 0.0);
    out.push_back(record_from_values(v));
  }
  return out;
}

/// Whether the L series has just passed a maximum (the moment a new period completes).
bool just_peaked(const std::vector<StepRecord>& r) {
  const size_t n = r.size();
  return n >= 3 && r[n - 2].L > r[n - 3].L && r[n - 2].L >= r[n - 1].L;
}

}  // namespace

analysis::SteadyState Simulation::analyse(const std::vector<StepRecord>& records) const {
  analysis::ShapeSeries s;
  for (const StepRecord& r : records) {
    s.t.push_back(r.t);
    s.L.push_back(r.L);
    s.W.push_back(r.W);
    s.S.push_back(r.S);
    s.D.push_back(r.D);
    s.D_xy.push_back(r.D_xy);
    s.phi_deg.push_back(r.phi_deg);
    s.marker_angle.push_back(r.marker_angle);
  }
  return analysis::analyse_steady_state(s, scene_.time.steady_tolerance, scene_.time.steady_test);
}

/// The open results file and the loop's state.
struct Simulation::Run {
  Run(const RunOptions& o, const config::SceneConfig& scene)
      : opt(o),
        h5(o.output_path, o.resume ? io::H5File::Mode::read_write : io::H5File::Mode::create),
        progress(o.quiet, 0.0, scene.time.t_end) {}
  const RunOptions& opt;
  io::H5File h5;
  RunState s, last_good;
  PrestressController control;
  std::vector<StepRecord> records;
  RunOutcome out;
  Progress progress;
  Clock::time_point wall0 = Clock::now();
  stokes::BieCounters counters0;  // the solver's totals when the run started
};

void Simulation::start(Run& run, const RunOptions& opt) {
  const bool prestressed = scene_.prestress.mode != config::PrestressMode::off;
  RunState& s = run.s;
  if (opt.resume) {
    s = read_checkpoint(run.h5, mesh_.n_nodes());
    truncate_to_checkpoint(run.h5);
    run.h5.set_attribute("/", "status", "incomplete");  // until finish(), as for a new run
    run.out.initial = read_records(run.h5).front();
  } else {
    run.h5.set_attribute("/", "status", "incomplete");
    write_run_header(run.h5, scene_, mesh_, shape_.scales(), x_ref_, &symmetry());
    s.x = opt.initial_x ? *opt.initial_x : x_ref_;
    if (opt.initial_x && !symmetry().trivial()) {  // exact images, as for the reference shape
      Eigen::Matrix3Xd reduced(3, symmetry().n_representatives());
      symmetry().restrict_to(s.x, reduced);
      symmetry().expand(reduced, s.x);
    }
    s.u = Eigen::Matrix3Xd::Zero(3, mesh_.n_nodes());
    s.du = Eigen::Matrix3Xd::Zero(3, mesh_.n_nodes());
    s.prestress.alpha =
        prestressed ? (opt.initial_x ? opt.initial_alpha : scene_.prestress.alpha) : 0.0;
    s.dt_next = scene_.time.dt;
    const mechanics::MembraneState m0 = model_->membrane_state(s.x, s.prestress.alpha);
    run.out.initial = record(0.0, s.x, s.prestress.alpha, m0, StepStats{});
    append_timeseries(run.h5, run.out.initial);
    append_frame(run.h5, *this, 0.0, s.prestress.alpha, s.x, m0);
    s.next_frame_t = scene_.output.frame_interval;
    s.next_checkpoint_t = scene_.output.checkpoint_interval;
    write_checkpoint(run.h5, s);
  }
  run.control = PrestressController(PrestressController::Gains{}, s.prestress);
  run.records = read_records(run.h5);
  run.out.final = run.records.back();  // the checkpoint's record on resume
  run.progress = Progress(opt.quiet, s.t, scene_.time.t_end);
  run.last_good = s;
  // A resumed run starts with a fresh preconditioner and no reusable first stage; so does the
  // uninterrupted one after every checkpoint (output()), and the two stay bit-for-bit equal.
  first_stage_.valid = false;
  model_->reset_preconditioner();
  radius_step_ = -1;
  radius_vector_.resize(3, 0);
}

StepStats Simulation::step(RunState& s, const RunState& before, double dt_limit) {
  const StepStats stats = advance(s, dt_limit);
  model_->smooth_geometry(before.x, s.x);  // dissertation §3.3: after every step (no-op when off)
  ++s.step;
  return stats;
}

void Simulation::output(Run& run, const StepRecord& r) {
  RunState& s = run.s;
  append_timeseries(run.h5, r);
  if (s.t >= s.next_frame_t - 1e-12) {
    const mechanics::MembraneState m = model_->membrane_state(s.x, s.prestress.alpha);
    append_frame(run.h5, *this, s.t, s.prestress.alpha, s.x, m);
    s.next_frame_t += scene_.output.frame_interval;
  }
  if (s.t >= s.next_checkpoint_t - 1e-12) {
    s.next_checkpoint_t += scene_.output.checkpoint_interval;
    write_checkpoint(run.h5, s);
    first_stage_.valid = false;
    model_->reset_preconditioner();
    radius_step_ = -1;
    radius_vector_.resize(3, 0);
  }
  run.out.final = r;
  run.records.push_back(r);
  run.progress.update(r, s.step);
}

bool Simulation::answered(Run& run) const {
  if (scene_.time.until != config::StopRule::steady || !just_peaked(run.records)) return false;
  run.out.steady = analyse(run.records);
  return run.out.steady.converged;
}

RunOutcome Simulation::finish(Run& run) {
  run.progress.finish();
  write_checkpoint(run.h5, run.s);
  run.out.steady = analyse(run.records);  // "transient" when the run is too short to tell
  write_steady(run.h5, run.out.steady);
  run.h5.set_attribute("/", "status",
                       run.out.status == RunStatus::complete ? "complete" : "incomplete");
  run.out.steps = run.s.step;
  run.out.final_x = run.s.x;
  run.out.final_alpha = run.s.prestress.alpha;
  run.out.wall_seconds = std::chrono::duration<double>(Clock::now() - run.wall0).count();
  run.out.solver = model_->solver_counters().since(run.counters0);
  return std::move(run.out);
}

std::optional<RunOutcome> Simulation::answered_before(const RunOptions& opt) const {
  if (!opt.resume) return std::nullopt;
  const io::H5File h5(opt.output_path, io::H5File::Mode::read_only);
  if (!h5.has_attribute("/", "status") || h5.attribute("/", "status") != "complete")
    return std::nullopt;
  const RunState s = read_checkpoint(h5, mesh_.n_nodes());
  const double t_end = scene_.time.t_end;
  const bool at_end = t_end - s.t <= 1e-12 * std::max(1.0, t_end);
  const std::vector<StepRecord> records = read_records(h5);
  const analysis::SteadyState steady = h5.exists("/steady") ? read_steady(h5) : analyse(records);
  // Before a later t_end the run continues, unless it stopped because its steady state was found
  // (a protocol's case resumed with a larger --t-max continues while it has not converged).
  if (!at_end && !(scene_.time.until == config::StopRule::steady && steady.converged))
    return std::nullopt;
  RunOutcome out;
  out.already_complete = true;
  out.status = RunStatus::complete;
  out.initial = records.front();
  out.final = records.back();
  out.steady = steady;
  out.steps = s.step;
  out.final_x = s.x;
  out.final_alpha = s.prestress.alpha;
  return out;
}

RunOutcome Simulation::run(const RunOptions& opt) {
  if (std::optional<RunOutcome> done = answered_before(opt)) return std::move(*done);
  Run run(opt, scene_);
  run.counters0 = model_->solver_counters();
  start(run, opt);
  RunState& s = run.s;
  const double t_end = scene_.time.t_end;
  try {
    while (t_end - s.t > 1e-12 * std::max(1.0, t_end)) {
      if (opt.interrupted && opt.interrupted->load()) {
        run.out.status = RunStatus::interrupted;
        break;
      }
      if (opt.threads) omp_set_num_threads(std::max(1, opt.threads()));
      run.last_good = s;
      const double limit = std::min({t_end, model_->parameters().capillary_number.next_switch(s.t),
                                     s.next_frame_t}) -
                           s.t;
      const StepStats stats = step(s, run.last_good, limit);
      run.out.evaluations += stats.evaluations;
      const StepRecord r = observe(s, stats);
      if (scene_.time.scheme != config::TimeScheme::rk4 && run.records.size() % 10 == 0)
        if (const std::optional<StepCollapse> c = step_collapse(run.records)) {
          char detail[160];
          std::snprintf(detail, sizeof detail,
                        "collapsed: the last %d steps averaged %.3g against the run's median %.3g",
                        kCollapseWindow, c->mean_dt, c->median_dt);
          throw NumericalError(s.t, "time step", detail,
                               "raise the resolution: the solver or the mesh is in trouble");
        }
      if (pid_) {
        run.control.update(r.area_error, r.dt);  // eq. 6.2: the next step uses the new alpha
        s.prestress = run.control.history();
      }
      output(run, r);
      if (answered(run)) break;  // the question is answered: stop here
    }
  } catch (const NumericalError& e) {
    run.out.status = RunStatus::failed;
    run.out.failure = e.what();
    run.h5.set_attribute("/", "failure", run.out.failure);
    s = run.last_good;  // keep the last good state so that nothing computed is lost
  }
  return finish(run);
}

}  // namespace vekta::dynamics
