// GMRES on small dense systems with known Krylov behaviour (stokes/gmres.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "stokes/gmres.hpp"
#include "tolerances.hpp"

using namespace vekta;

namespace {

/// A = I + a nonsymmetric perturbation with 12 distinct eigenvalues: GMRES without restart is
/// exact after at most 12 iterations, and reaches 1e-10 long before.
Eigen::MatrixXd test_matrix() {
  const int n = 12;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) {
    A(i, i) += 0.1 * i;
    for (int j = 0; j < n; ++j)
      if (i != j) A(i, j) += 0.02 * std::sin(1.0 + i + 3 * j);
  }
  return A;
}

}  // namespace

TEST(Gmres, FullCycleIsExactWithinTheDimensionAndCountsOneApplicationPerIteration) {
  const Eigen::MatrixXd A = test_matrix();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(12, 1.0, 2.0);
  int applications = 0;
  const auto op = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    ++applications;
    y = A * x;
  };
  stokes::GmresWorkspace ws;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  const stokes::GmresReport r = stokes::gmres(op, nullptr, b, x, 1e-12, 40, 100, ws);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 12);
  // One cycle from a zero start: no residual application before it and none after.
  EXPECT_EQ(r.applications, r.iterations);
  EXPECT_EQ(applications, r.iterations);
  EXPECT_LT((A * x - b).norm() / b.norm(), tol::kGmresFullCycle);
}

TEST(Gmres, ExactRightPreconditionerConvergesInOneIteration) {
  const Eigen::MatrixXd A = test_matrix();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(12, -1.0, 3.0);
  const auto op = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = A * x; };
  const auto prec = [&](const Eigen::VectorXd& v, Eigen::VectorXd& z) { z = lu.solve(v); };
  const stokes::VectorMap m(prec);
  stokes::GmresWorkspace ws;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  const stokes::GmresReport r = stokes::gmres(op, &m, b, x, 1e-12, 40, 100, ws);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT((A * x - b).norm() / b.norm(), tol::kGmresExactPreconditioner);
}

TEST(Gmres, RestartedCyclesReportTheirResiduals) {
  // Restart after 3: several cycles, each starting from a recomputed residual.
  const Eigen::MatrixXd A = test_matrix();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(12);
  const auto op = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = A * x; };
  stokes::GmresWorkspace ws;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  const stokes::GmresReport r = stokes::gmres(op, nullptr, b, x, 1e-10, 3, 200, ws);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.iterations, 3);
  const int cycles = (r.iterations + 2) / 3;
  EXPECT_EQ(r.applications,
            r.iterations + cycles - 1);  // a residual before every cycle but the first
  EXPECT_LT((A * x - b).norm() / b.norm(), tol::kGmresRestarted);
}
