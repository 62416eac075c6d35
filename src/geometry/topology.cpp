#include "geometry/topology.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vekta::geometry {
namespace {

struct FaceFrame {
  Eigen::Vector3d centre, du, dv;  // du x dv = centre (outward, right-handed)
};

const std::array<FaceFrame, 6>& face_frames() {
  static const std::array<FaceFrame, 6> frames = {{
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},   // +x
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},  // -x
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},   // +y
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},  // -y
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   // +z
      {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},  // -z
  }};
  return frames;
}

}  // namespace

Eigen::Vector3d equiangular_point(int face, double s, double t) {
  // Equiangular gnomonic projection: the parameter is proportional to the angle on the face.
  const FaceFrame& f = face_frames()[static_cast<size_t>(face)];
  const double q = std::numbers::pi / 4.0;
  const Eigen::Vector3d p = f.centre + std::tan(q * s) * f.du + std::tan(q * t) * f.dv;
  return p.normalized();
}

Topology Topology::cube_sphere() {
  Topology topo;
  for (int f = 0; f < 6; ++f) topo.elements_.push_back(Element{f});
  return topo;
}

std::string Topology::element_counts() {
  std::string out;
  for (int rows = 1; rows <= kMaxRows; ++rows)
    out += (rows == 1 ? "" : rows == kMaxRows ? " or " : ", ") + std::to_string(6 + 4 * (rows - 1));
  return out;
}

bool Topology::supported(int n_elements) {
  return n_elements >= kMinElements && n_elements <= kMaxElements && (n_elements - 6) % 4 == 0;
}

Topology Topology::with_elements(int n_elements) {
  if (!supported(n_elements))
    throw std::invalid_argument("Topology: N_E must be " + element_counts() + ", got " +
                                std::to_string(n_elements));
  Topology topo = cube_sphere();
  const int rows = 1 + (n_elements - 6) / 4;
  if (rows > 1) topo.split_around_axis(1, rows);
  return topo;
}

void Topology::split(int k, int dir, int parts) {
  if (k < 0 || k >= size() || parts < 1 || (dir != 0 && dir != 1))
    throw std::invalid_argument("Topology::split: bad arguments");
  const Element e = elements_[static_cast<size_t>(k)];
  std::vector<Element> pieces;
  for (int p = 0; p < parts; ++p) {
    Element c = e;
    if (dir == 0) {
      c.s0 = e.s0 + (e.s1 - e.s0) * p / parts;
      c.s1 = e.s0 + (e.s1 - e.s0) * (p + 1) / parts;
    } else {
      c.t0 = e.t0 + (e.t1 - e.t0) * p / parts;
      c.t1 = e.t0 + (e.t1 - e.t0) * (p + 1) / parts;
    }
    pieces.push_back(c);
  }
  elements_.erase(elements_.begin() + k);
  elements_.insert(elements_.begin() + k, pieces.begin(), pieces.end());
}

void Topology::split_around_axis(int axis, int parts) {
  for (int k = 0; k < size(); ++k) {
    const FaceFrame& f = face_frames()[static_cast<size_t>(elements_[static_cast<size_t>(k)].face)];
    if (std::abs(f.centre(axis)) > 0.5) continue;  // a cap of this axis
    const int dir = std::abs(f.du(axis)) > 0.5 ? 0 : 1;
    split(k, dir, parts);
    k += parts - 1;
  }
}

Eigen::Vector3d Topology::unit_sphere_point(int k, double xi, double eta) const {
  const Element& e = element(k);
  const double s = e.s0 + 0.5 * (xi + 1.0) * (e.s1 - e.s0);
  const double t = e.t0 + 0.5 * (eta + 1.0) * (e.t1 - e.t0);
  return equiangular_point(e.face, s, t);
}

}  // namespace vekta::geometry
