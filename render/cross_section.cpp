#include "render/cross_section.hpp"

namespace vekta::render {

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cross_section_y0(const TriangleMesh& tri) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  for (size_t t = 0; t + 2 < tri.index.size(); t += 3) {
    Eigen::Vector3d hit[3];
    int n = 0;
    for (size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = tri.position.col(tri.index[t + k]);
      const Eigen::Vector3d b = tri.position.col(tri.index[t + (k + 1) % 3]);
      // Half-open test (a_y < 0 <= b_y or b_y < 0 <= a_y): a vertex on the plane counts once.
      if ((a.y() < 0.0) != (b.y() < 0.0) && n < 3) {
        const double s = a.y() / (a.y() - b.y());
        hit[n++] = a + s * (b - a);
      }
    }
    if (n == 2) out.emplace_back(hit[0], hit[1]);
  }
  return out;
}

}  // namespace vekta::render
