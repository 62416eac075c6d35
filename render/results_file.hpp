#pragma once
// Reading a results file of `vekta simulate` (docs/results-format.md, "Run file") for drawing.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/names.hpp"

namespace vekta::render {

/// The surface fields a picture can be coloured by (docs/results-format.md: /frames/<name>, per
/// node).
enum class ColorField { none, tension_max, tension_min, area_dilation, prestress };
inline constexpr auto kColorFieldNames =
    names::table<ColorField>({{ColorField::none, "none"},
                              {ColorField::tension_max, "tension_max"},
                              {ColorField::tension_min, "tension_min"},
                              {ColorField::area_dilation, "area_dilation"},
                              {ColorField::prestress, "prestress"}});
inline std::string to_string(ColorField f) {
  return std::string(names::name_of(kColorFieldNames, f));
}

class RunFile {
 public:
  /// Reads sizes, units and frame times; throws InputError (exit 2) naming the file and the
  /// missing dataset.
  explicit RunFile(const std::string& path);

  const std::string& path() const { return path_; }
  int n_elements() const { return n_elements_; }
  int n_b() const { return n_b_; }
  int n_frames() const { return static_cast<int>(t_.size()); }
  const std::vector<double>& times() const { return t_; }  // units of 1/G
  /// Micrometres per solver length unit: length_to_R0 * R0_um.
  double um_per_unit() const { return um_per_unit_; }
  /// The capillary number of the scene (/scene/resolved), when recorded.
  std::optional<double> capillary_number() const { return capillary_number_; }

  /// Node positions of frame f, shape [3, N_E N_B^2] (SurfaceMesh layout), solver unit.
  Eigen::Matrix3Xd positions(int f) const;
  /// Node field of frame f, shape [N] (prestress: the frame's alpha at every node); throws
  /// InputError when the file has no such field. Empty for ColorField::none.
  Eigen::VectorXd field(int f, ColorField which) const;
  /// Range of the field over the frames `frames`.
  std::pair<double, double> field_range(const std::vector<int>& frames, ColorField which) const;
  /// Index of the frame nearest to time t; throws InputError when t is outside the run.
  int frame_at_time(double t) const;

 private:
  std::vector<double> read(const std::string& dataset,
                           std::vector<unsigned long long>* shape) const;
  double prestress_at(double t) const;

  std::string path_;
  int n_elements_ = 0, n_b_ = 0;
  double um_per_unit_ = 1.0;
  std::optional<double> capillary_number_;
  std::vector<double> t_;
  std::vector<double> x_;  // /frames/x, shape [F, N_E, N_B, N_B, 3]
};

}  // namespace vekta::render
