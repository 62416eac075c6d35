#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "dynamics/flows.hpp"
#include "dynamics/integrators.hpp"
#include "dynamics/prestress_controller.hpp"
#include "tolerances.hpp"

using namespace vekta::dynamics;

namespace {
// Rigid rotation about z at unit rate: x(t) = R_z(t) x(0).
const VelocityFn kRotation = [](double, const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd u(3, x.cols());
  u.row(0) = -x.row(1);
  u.row(1) = x.row(0);
  u.row(2).setZero();
  return u;
};

double rotation_error(double dt, bool rk4) {
  Eigen::Matrix3Xd x(3, 2);
  x << 1, 0.3, 0, -0.5, 0.2, 0.7;
  const Eigen::Matrix3Xd x0 = x;
  const int n = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 0; k < n; ++k)
    x = rk4 ? rk4_step(kRotation, k * dt, x, dt)
            : bogacki_shampine_step(kRotation, k * dt, x, dt).x;
  const Eigen::Matrix3Xd exact =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * x0;
  return (x - exact).cwiseAbs().maxCoeff();
}
}  // namespace

TEST(RungeKutta4, FourthOrderOnRigidRotation) {
  const double ratio = rotation_error(0.1, true) / rotation_error(0.05, true);
  EXPECT_NEAR(std::log2(ratio), 4.0, vekta::tol::kRk4Order);
}

TEST(BogackiShampine, ThirdOrderOnRigidRotationAndErrorEstimateIsThirdOrder) {
  const double ratio = rotation_error(0.1, false) / rotation_error(0.05, false);
  EXPECT_NEAR(std::log2(ratio), 3.0, vekta::tol::kBogackiShampineOrder);
  Eigen::Matrix3Xd x(3, 1);
  x << 1, 0, 0;
  const double e1 = bogacki_shampine_step(kRotation, 0, x, 0.1).error;
  const double e2 = bogacki_shampine_step(kRotation, 0, x, 0.05).error;
  // The local error of the embedded 2nd-order pair.
  EXPECT_NEAR(std::log2(e1 / e2), 3.0, vekta::tol::kErrorEstimateOrder);
}

TEST(StepController, ShrinksOnRejectionAndGrowsOnSmallError) {
  StepController c(1e-6, 1e-9, 1.0);
  double next;
  EXPECT_FALSE(c.accept(1e-4, 0.01, &next));
  EXPECT_LT(next, 0.01);
  EXPECT_TRUE(c.accept(1e-9, 0.01, &next));
  EXPECT_GT(next, 0.01);
  EXPECT_LE(next, 0.02);  // growth is limited to a factor of 2
}

TEST(PrestressController, ReproducesDissertationEquation62AtItsSampleTime) {
  PrestressController pid;
  const double dt = 5e-4;
  const double e[] = {0.01, 0.02, -0.005, 0.0};
  // α_n = α_{n-1} + 3 e_n − 3 e_{n-1} + e_{n-2} with K_p = K_i = K_d = 1.
  double alpha = 0, e1 = 0, e2 = 0;
  for (double en : e) {
    alpha += 3 * en - 3 * e1 + e2;
    e2 = e1;
    e1 = en;
    EXPECT_NEAR(pid.update(en, dt), alpha, vekta::tol::kPidEquation);
  }
}

TEST(PrestressController, SampleTimeScalingKeepsIntegralActionPerUnitTime) {
  // A constant error e for a time T raises α by K_i e T / Δt_0 (+ the proportional kick),
  // whatever the step.
  PrestressController a, b;
  for (int k = 0; k < 100; ++k) a.update(1e-3, 5e-4);
  for (int k = 0; k < 50; ++k) b.update(1e-3, 1e-3);
  EXPECT_NEAR(a.alpha(), b.alpha(), vekta::tol::kPidSampleTimeScaling);
  EXPECT_NEAR(a.alpha(), 1e-3 * (1.0 + 100.0), vekta::tol::kPidIntegral);  // K_p e + Σ K_i e
}

TEST(CaSchedule, PiecewiseConstantSteps) {
  const CaSchedule s({{0.0, 1.5}, {10.0, 1.75}, {20.0, 2.0}});
  EXPECT_DOUBLE_EQ(s.at(0.0), 1.5);
  EXPECT_DOUBLE_EQ(s.at(9.999), 1.5);
  EXPECT_DOUBLE_EQ(s.at(10.0), 1.75);
  EXPECT_DOUBLE_EQ(s.at(25.0), 2.0);
  EXPECT_DOUBLE_EQ(s.next_switch(5.0), 10.0);
  EXPECT_TRUE(std::isinf(s.next_switch(20.0)));
  EXPECT_THROW(CaSchedule({{1.0, 1.5}}), std::invalid_argument);
}

TEST(Flows, ShearAndPlanarExtensionGradients) {
  const Eigen::Matrix3d g = flow_gradient(vekta::config::FlowKind::shear);
  EXPECT_EQ((g * Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(0.3, 0, 0));
  const Eigen::Matrix3d e = flow_gradient(vekta::config::FlowKind::extensional);
  EXPECT_EQ((e * Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(0.1, -0.2, 0));
}

namespace {
/// RKC over unit time on du/dt = -k u + rotation (a stiff diagonal decay plus a rigid rotation):
/// the error against the exact solution.
double rkc_error(double dt, double k, int stages) {
  const VelocityFn f = [k](double, const Eigen::Matrix3Xd& x) {
    Eigen::Matrix3Xd u = -k * x;
    u.row(0) -= x.row(1);
    u.row(1) += x.row(0);
    return u;
  };
  Eigen::Matrix3Xd x(3, 2);
  x << 1, 0.3, 0, -0.5, 0.2, 0.7;
  const Eigen::Matrix3Xd x0 = x;
  Eigen::Matrix3Xd f0 = f(0.0, x);
  const int n = static_cast<int>(std::lround(1.0 / dt));
  for (int j = 0; j < n; ++j) {
    ChebyshevStep s = rkc_step(f, j * dt, x, f0, dt, stages);
    x = std::move(s.x);
    f0 = std::move(s.f1);
  }
  const Eigen::Matrix3Xd exact =
      std::exp(-k) * (Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * x0);
  return (x - exact).cwiseAbs().maxCoeff();
}
}  // namespace

TEST(RungeKuttaChebyshev, SecondOrderAndStableAlongTheNegativeAxis) {
  // Second order on a mildly damped rotation, with any number of stages.
  for (const int s : {2, 5, 10}) {
    const double ratio = rkc_error(0.05, 0.5, s) / rkc_error(0.025, 0.5, s);
    EXPECT_NEAR(std::log2(ratio), 2.0, vekta::tol::kRkcOrder) << s << " stages";
  }
  // Stiff decay at dt k = 0.9 of the stability interval of s stages: bounded and accurate,
  // while the same step with 3 stages, far outside its interval, blows up.
  const int s = 8;
  const double dt = 0.05, k = 0.9 * rkc_stable_interval(s) / dt;
  EXPECT_LT(rkc_error(dt, k, s), vekta::tol::kRkcStiff);
  EXPECT_GT(rkc_error(dt, k, 3), 1.0);
  EXPECT_GE(rkc_stages(dt * k), s - 1);  // the stage rule asks for about that many
}
