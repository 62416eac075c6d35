#include "stokes/symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vekta::stokes {
namespace {

constexpr double kSameSpherePoint = 1e-10;  // as SurfaceMesh's coincidence test

/// The node images of the reflection with sign vector s, or empty if s does not map the mesh's
/// unit-sphere parametrisation onto itself (element onto element, node onto node).
std::vector<int> mesh_images(const geometry::SurfaceMesh& mesh, const Eigen::Vector3d& s) {
  const int ne = mesh.n_elements(), nn = mesh.nodes_per_element();
  const Eigen::Matrix3Xd& sphere = mesh.unit_sphere_nodes();
  std::vector<int> image(static_cast<size_t>(mesh.n_nodes()), -1);
  for (int e = 0; e < ne; ++e) {
    const Eigen::Vector3d centre = s.cwiseProduct(mesh.topology().unit_sphere_point(e, 0.0, 0.0));
    int target = -1;
    for (int f = 0; f < ne && target < 0; ++f)
      if ((mesh.topology().unit_sphere_point(f, 0.0, 0.0) - centre).norm() < kSameSpherePoint)
        target = f;
    if (target < 0) return {};
    for (int a = 0; a < nn; ++a) {
      const Eigen::Vector3d p = s.cwiseProduct(sphere.col(e * nn + a));
      for (int b = 0; b < nn; ++b)
        if ((sphere.col(target * nn + b) - p).norm() < kSameSpherePoint) {
          image[static_cast<size_t>(e * nn + a)] = target * nn + b;
          break;
        }
      if (image[static_cast<size_t>(e * nn + a)] < 0) return {};
    }
  }
  return image;
}

std::string element_name(const Eigen::Vector3d& s) {
  const int negative = (s.array() < 0).count();
  if (negative == 3) return "inversion";
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (negative == 1 && s(k) < 0) return std::string("m_") + axis[k];  // the mirror k -> -k
    if (negative == 2 && s(k) > 0) return std::string("C2") + axis[k];  // the half turn about k
  }
  return "identity";
}

}  // namespace

Symmetry Symmetry::build(int n, std::vector<Eigen::Vector3d> signs,
                         std::vector<std::vector<int>> images) {
  Symmetry s;
  s.elements_ = std::move(signs);
  s.images_ = std::move(images);
  s.rep_of_.assign(static_cast<size_t>(n), -1);
  s.factor_.resize(3, n);
  for (int node = 0; node < n; ++node) {
    if (s.rep_of_[static_cast<size_t>(node)] >= 0) continue;
    // node is the smallest index of its orbit: its representative.
    const int r = static_cast<int>(s.reps_.size());
    s.reps_.push_back(node);
    Eigen::Vector3d projection = Eigen::Vector3d::Zero();
    int stabiliser = 0;
    for (size_t g = 0; g < s.elements_.size(); ++g)
      if (s.images_[g][static_cast<size_t>(node)] == node) {
        projection += s.elements_[g];
        ++stabiliser;
      }
    projection /= stabiliser;
    for (size_t g = 0; g < s.elements_.size(); ++g) {
      const int m = s.images_[g][static_cast<size_t>(node)];
      if (s.rep_of_[static_cast<size_t>(m)] >= 0) continue;
      s.rep_of_[static_cast<size_t>(m)] = r;
      s.factor_.col(m) = s.elements_[g].cwiseProduct(projection);
    }
  }
  return s;
}

Symmetry Symmetry::none(const geometry::SurfaceMesh& mesh) {
  std::vector<int> identity(static_cast<size_t>(mesh.n_nodes()));
  for (int k = 0; k < mesh.n_nodes(); ++k) identity[static_cast<size_t>(k)] = k;
  return build(mesh.n_nodes(), {Eigen::Vector3d::Ones()}, {identity});
}

Symmetry Symmetry::detect(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                          const Eigen::Matrix3d& grad, double tolerance) {
  if (x.cols() != mesh.n_nodes())
    throw std::invalid_argument("Symmetry::detect: x must have one column per node");
  const double scale = x.colwise().norm().maxCoeff();
  std::vector<Eigen::Vector3d> signs;
  std::vector<std::vector<int>> images;
  for (int code = 0; code < 8; ++code) {  // code 0 is the identity
    const Eigen::Vector3d s(code & 1 ? -1.0 : 1.0, code & 2 ? -1.0 : 1.0, code & 4 ? -1.0 : 1.0);
    bool flow_ok = true;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (s(i) != s(j) && grad(i, j) != 0.0) flow_ok = false;
    if (!flow_ok) continue;
    std::vector<int> image = mesh_images(mesh, s);
    if (image.empty()) continue;
    bool shape_ok = true;
    for (int k = 0; k < mesh.n_nodes() && shape_ok; ++k)
      shape_ok = (x.col(image[static_cast<size_t>(k)]) - s.cwiseProduct(x.col(k))).norm() <=
                 tolerance * scale;
    if (!shape_ok) continue;
    signs.push_back(s);
    images.push_back(std::move(image));
  }
  return build(mesh.n_nodes(), std::move(signs), std::move(images));
}

Symmetry Symmetry::restricted(const Symmetry& full, const std::vector<Eigen::Vector3d>& allowed) {
  std::vector<Eigen::Vector3d> signs;
  std::vector<std::vector<int>> images;
  for (size_t g = 0; g < full.elements_.size(); ++g) {
    const bool keep =
        g == 0 || std::any_of(allowed.begin(), allowed.end(),
                              [&](const Eigen::Vector3d& a) { return a == full.elements_[g]; });
    if (!keep) continue;
    signs.push_back(full.elements_[g]);
    images.push_back(full.images_[g]);
  }
  // The subset must be closed under composition (products of sign vectors).
  for (const auto& a : signs)
    for (const auto& b : signs)
      if (std::none_of(signs.begin(), signs.end(),
                       [&](const Eigen::Vector3d& c) { return c == a.cwiseProduct(b); }))
        throw std::invalid_argument(
            "Symmetry::restricted: the allowed reflections do not form a group");
  return build(static_cast<int>(full.rep_of_.size()), std::move(signs), std::move(images));
}

std::string Symmetry::name() const {
  if (trivial()) return "none";
  std::string out;
  for (size_t g = 1; g < elements_.size(); ++g)
    out += (g > 1 ? ", " : "") + element_name(elements_[g]);
  return out;
}

void Symmetry::expand(const Eigen::Ref<const Eigen::Matrix3Xd>& reduced,
                      Eigen::Ref<Eigen::Matrix3Xd> full) const {
  for (Eigen::Index n = 0; n < full.cols(); ++n)
    full.col(n) = factor_.col(n).cwiseProduct(reduced.col(rep_of_[static_cast<size_t>(n)]));
}

void Symmetry::restrict_to(const Eigen::Ref<const Eigen::Matrix3Xd>& full,
                           Eigen::Ref<Eigen::Matrix3Xd> reduced) const {
  for (size_t r = 0; r < reps_.size(); ++r) {
    const int node = reps_[r];
    reduced.col(static_cast<Eigen::Index>(r)) = factor_.col(node).cwiseProduct(full.col(node));
  }
}

double Symmetry::asymmetry(const Eigen::Ref<const Eigen::Matrix3Xd>& full) const {
  double worst = 0.0;
  for (Eigen::Index n = 0; n < full.cols(); ++n) {
    const int rep = reps_[static_cast<size_t>(rep_of_[static_cast<size_t>(n)])];
    // c_rep = P (a 0/1 projection for sign groups), so c_n ∘ full_rep is the invariant image.
    worst = std::max(
        worst, (full.col(n) - factor_.col(n).cwiseProduct(full.col(rep))).cwiseAbs().maxCoeff());
  }
  return worst;
}

bool Symmetry::admits_flow(const Eigen::Vector3d& U, const Eigen::Matrix3d& grad) const {
  for (const Eigen::Vector3d& s : elements_)
    for (int i = 0; i < 3; ++i) {
      if (s(i) < 0 && U(i) != 0.0) return false;
      for (int j = 0; j < 3; ++j)
        if (s(i) != s(j) && grad(i, j) != 0.0) return false;
    }
  return true;
}

}  // namespace vekta::stokes
