#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace vekta::render {

Eigen::Vector2d Camera::to_pixel(const Eigen::Vector3d& world, int width, int height) const {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height};
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d ortho(double half_w, double half_h, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_w;
  m(1, 1) = 1.0 / half_h;
  m(2, 2) = -2.0 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

Eigen::Matrix4d perspective(double fovy_deg, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m;
}

namespace {

Camera ortho_camera(const Eigen::Vector3d& centre, const Eigen::Vector3d& towards_eye,
                    const Eigen::Vector3d& up, double half_height, double aspect,
                    double depth_reach) {
  Camera cam;
  const double d = 2.0 * depth_reach;
  cam.view = look_at(centre + d * towards_eye, centre, up);
  cam.projection = ortho(half_height * aspect, half_height, d - depth_reach, d + depth_reach);
  cam.orthographic = true;
  return cam;
}

}  // namespace

Camera camera_xy(const Eigen::Vector3d& centre, double half_height, double aspect,
                 double depth_reach) {
  return ortho_camera(centre, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), half_height,
                      aspect, depth_reach);
}

Camera camera_xz(const Eigen::Vector3d& centre, double half_height, double aspect,
                 double depth_reach) {
  return ortho_camera(centre, -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), half_height,
                      aspect, depth_reach);
}

Camera camera_orbit(const Eigen::Vector3d& centre, double radius, double aspect,
                    const OrbitView& orbit) {
  const double deg = std::numbers::pi / 180.0;
  const double az = orbit.azimuth_deg * deg, el = orbit.elevation_deg * deg;
  const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  // A sphere of radius r subtends 2 asin(r/d); 70 % of the vertical field of view.
  const double half_fov = 0.5 * orbit.fovy_deg * deg;
  const double dist = orbit.distance > 0.0 ? orbit.distance : radius / std::sin(0.70 * half_fov);
  Camera cam;
  cam.view = look_at(centre + dist * dir, centre, Eigen::Vector3d::UnitZ());
  cam.projection =
      perspective(orbit.fovy_deg, aspect, std::max(1e-3, dist - 2.0 * radius), dist + 2.0 * radius);
  cam.orthographic = false;
  return cam;
}

}  // namespace vekta::render
