#pragma once
// Restarted GMRES(m) with modified Gram-Schmidt and Givens rotations [Saad & Schultz 1986],
// matrix-free and right-preconditioned: it solves A M⁻¹ y = b, x = M⁻¹ y, so the residual it
// minimises and reports is that of A x = b itself. Written here rather than taken from Eigen's
// unsupported IterativeSolvers so that the warm start, the restart length, the iteration count
// and the residual are explicit, the arithmetic is serial and deterministic (the operator owns
// the OpenMP parallelism), and its workspace is reused across solves.
#include <Eigen/Core>

namespace vekta::stokes {

/// A non-owning reference to a callable y = f(x) on vectors (no allocation, unlike std::function).
class VectorMap {
 public:
  template <class F>
  VectorMap(const F& f)  // NOLINT(google-explicit-constructor): converts any callable reference
      : object_(&f), call_([](const void* o, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
          (*static_cast<const F*>(o))(x, y);
        }) {}
  void operator()(const Eigen::VectorXd& x, Eigen::VectorXd& y) const { call_(object_, x, y); }

 private:
  const void* object_;
  void (*call_)(const void*, const Eigen::VectorXd&, Eigen::VectorXd&);
};

struct GmresReport {
  int iterations = 0;     // applications of A inside the Krylov cycles
  int applications = 0;   // all applications of A (iterations + one residual per cycle)
  double residual = 0.0;  // ||b - A x|| / ||b|| at return: the Givens estimate of the last cycle
  bool converged = false;
};

/// The Krylov basis and Hessenberg matrix, kept between solves of the same size.
struct GmresWorkspace {
  Eigen::MatrixXd V, H;
  Eigen::VectorXd cs, sn, g, w, z, r, y;
  void reserve(Eigen::Index n, int restart);
};

/// One GMRES solve as a sequence of operator requests, so that the caller applies the operator
/// (to several solves at once, for example: BoundaryIntegralSolver::solve_with_response):
///   GmresSolve s(M, b, x, ...);
///   while (const Eigen::VectorXd* v = s.request()) { A(*v, s.result()); s.deliver(); }
/// The arithmetic is that of gmres() below, which is this loop. x and b must outlive it.
class GmresSolve {
 public:
  GmresSolve(const VectorMap* M, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
             int restart, int max_iterations, GmresWorkspace& ws);
  /// The vector the operator is to be applied to next, or null once the solve has ended.
  const Eigen::VectorXd* request() const;
  /// Where the operator's value at *request() goes before deliver().
  Eigen::VectorXd& result() { return ws_->w; }
  /// Take the operator's value in result() and advance to the next request.
  void deliver();
  const GmresReport& report() const { return report_; }

 private:
  enum class State { residual, cycle, done };
  void start_cycle();     // from the residual in ws.r
  void load_direction();  // the next Krylov direction (preconditioned) to apply A to
  void finish_cycle();    // the least-squares update of x, then stop or restart

  const VectorMap* M_;
  const Eigen::VectorXd* b_;
  Eigen::VectorXd* x_;
  int restart_, max_iterations_;
  GmresWorkspace* ws_;
  double bnorm_ = 0, target_ = 0;
  int k_ = 0, cycle_length_ = 0;
  State state_ = State::done;
  GmresReport report_;
};

/// Solve A x = b to relative residual `tolerance`, starting from the x passed in; M (may be
/// null) applies the right preconditioner z = M⁻¹ v.
GmresReport gmres(VectorMap A, const VectorMap* M, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  double tolerance, int restart, int max_iterations, GmresWorkspace& ws);

}  // namespace vekta::stokes
