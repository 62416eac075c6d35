#include "mechanics/stretch.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace vekta::mechanics {

Eigen::Matrix3d strain_tensor(const Eigen::Vector3d& t1, const Eigen::Vector3d& t2,
                              const Eigen::Vector3d& T1_contra, const Eigen::Vector3d& T2_contra) {
  return t1 * T1_contra.transpose() + t2 * T2_contra.transpose();
}

PrincipalStretches principal_stretches(const Eigen::Vector3d& t1, const Eigen::Vector3d& t2,
                                       const Eigen::Vector3d& T1_contra,
                                       const Eigen::Vector3d& T2_contra) {
  const Eigen::Vector3d e1 = t1.normalized();
  const Eigen::Vector3d e2 = t1.cross(t2).normalized().cross(e1);
  // V² = A Aᵀ = G^{ab} t_a t_bᵀ with G^{ab} = T^a·T^b; in the basis (e1, e2): M = F G Fᵀ,
  // F_ia = e_i·t_a.
  Eigen::Matrix2d F;
  F << e1.dot(t1), e1.dot(t2), e2.dot(t1), e2.dot(t2);
  Eigen::Matrix2d G;
  G << T1_contra.dot(T1_contra), T1_contra.dot(T2_contra), T1_contra.dot(T2_contra),
      T2_contra.dot(T2_contra);
  const Eigen::Matrix2d M = F * G * F.transpose();
  const double mean = 0.5 * (M(0, 0) + M(1, 1));
  const double half_diff = 0.5 * (M(0, 0) - M(1, 1));
  const double radius = std::hypot(half_diff, M(0, 1));
  const double angle = 0.5 * std::atan2(M(0, 1), half_diff);  // eigenvector of mean + radius
  PrincipalStretches s;
  s.l1 = std::sqrt(mean + radius);
  s.l2 = std::sqrt(std::max(mean - radius, 0.0));
  s.b1 = std::cos(angle) * e1 + std::sin(angle) * e2;
  s.b2 = -std::sin(angle) * e1 + std::cos(angle) * e2;
  return s;
}

Eigen::Matrix3d tension_tensor(const PrincipalStretches& s, const PrincipalTensions& tau) {
  return tau.t1 * s.b1 * s.b1.transpose() + tau.t2 * s.b2 * s.b2.transpose();
}

}  // namespace vekta::mechanics
