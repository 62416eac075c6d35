#pragma once
// Block-structured element topologies on the unit sphere (dissertation §3.2, Fig. 3.1).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace vekta::geometry {

/// One quadrilateral element: the sub-rectangle [s0,s1] x [t0,t1] of the equiangular
/// parameters (s, t) in [-1,1]^2 of one cube face. Its own parameters (xi, eta) in [-1,1]^2
/// map affinely onto that sub-rectangle.
struct Element {
  int face;  // 0..5: +x, -x, +y, -y, +z, -z
  double s0 = -1.0, s1 = 1.0;
  double t0 = -1.0, t1 = 1.0;
};

/// A closed surface made of quadrilateral elements, each a patch of one cube face projected
/// onto the unit sphere. For each face, d/ds x d/dt points outward.
class Topology {
 public:
  /// N_E = 6: the equiangular cube-sphere.
  static Topology cube_sphere();
  /// N_E = 6, 10, 14 or 18: the cube-sphere, split around the y axis (vorticity) into `rows`
  /// rows of four elements (rows = 1, 2, 3, 4), plus the two caps at ±y. An even number of rows
  /// (N_E = 10, 18) puts element edges on the plane y = 0, where the ridge of a capsule in
  /// planar extension forms (docs/validation.md §J″).
  static Topology with_elements(int n_elements);
  /// Whether with_elements() builds N_E = n_elements: 6 + 4 (rows - 1) for rows = 1..kMaxRows.
  static bool supported(int n_elements);
  static constexpr int kMaxRows = 4;
  static constexpr int kMinElements = 6, kMaxElements = 6 + 4 * (kMaxRows - 1);
  /// The supported N_E, for messages: "6, 10, 14 or 18".
  static std::string element_counts();

  /// Split element k into `parts` equal pieces along parametric direction `dir` (0: xi, 1: eta).
  void split(int k, int dir, int parts);
  /// Split every element of a face whose normal is perpendicular to `axis` into `parts` pieces
  /// along the parametric direction that runs parallel to `axis`.
  void split_around_axis(int axis, int parts);

  int size() const { return static_cast<int>(elements_.size()); }
  const Element& element(int k) const { return elements_[static_cast<size_t>(k)]; }

  /// The unit-sphere point of element k at its parameters (xi, eta).
  Eigen::Vector3d unit_sphere_point(int k, double xi, double eta) const;

 private:
  std::vector<Element> elements_;
};

/// The unit-sphere point of cube face `face` at equiangular parameters (s, t) in [-1,1]^2.
Eigen::Vector3d equiangular_point(int face, double s, double t);

}  // namespace vekta::geometry
