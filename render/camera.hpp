#pragma once
// Cameras: OpenGL view and projection matrices (column-major, as glLoadMatrixd takes them).
#include <Eigen/Core>

namespace vekta::render {

struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // world -> eye
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // eye -> clip
  bool orthographic = true;
  /// Pixel position (x right, y down, pixel centres at k + ½) of a world point in a
  /// width x height image.
  Eigen::Vector2d to_pixel(const Eigen::Vector3d& world, int width, int height) const;
};

/// Right-handed look-at: the eye at `eye` looks at `target`, `up` points up in the image.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up);
/// glOrtho(-half_w, half_w, -half_h, half_h, near, far).
Eigen::Matrix4d ortho(double half_w, double half_h, double near, double far);
/// gluPerspective(fovy, aspect, near, far), fovy in degrees.
Eigen::Matrix4d perspective(double fovy_deg, double aspect, double near, double far);

/// The microscope view along z: x to the right, y up, seen from +z. `half_height` is half the
/// image height in world units; the width follows from `aspect` = width / height.
Camera camera_xy(const Eigen::Vector3d& centre, double half_height, double aspect,
                 double depth_reach);
/// The shear plane xz seen from -y: x to the right, z up.
Camera camera_xz(const Eigen::Vector3d& centre, double half_height, double aspect,
                 double depth_reach);

/// A perspective orbit camera: azimuth about z from +x, elevation above the xy plane,
/// distance from `centre`; z is up.
struct OrbitView {
  double azimuth_deg = -60.0, elevation_deg = 30.0;
  double distance = 0.0;  // 0: chosen so that a sphere of `radius` fills ~70 % of the height
  double fovy_deg = 30.0;
};
Camera camera_orbit(const Eigen::Vector3d& centre, double radius, double aspect,
                    const OrbitView& orbit);

}  // namespace vekta::render
