#include "render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vekta::render {

namespace {

// viridis at t = k / 32, k = 0..32 (see the header).
constexpr std::array<std::array<double, 3>, 33> kViridis{{
    {0.267004, 0.004874, 0.329415}, {0.276987, 0.050151, 0.375542}, {0.282302, 0.094624, 0.417024},
    {0.282902, 0.135449, 0.453035}, {0.278919, 0.174879, 0.482972}, {0.270788, 0.213324, 0.506643},
    {0.259266, 0.250672, 0.524378}, {0.245374, 0.286704, 0.536971}, {0.230223, 0.321297, 0.545488},
    {0.214836, 0.354470, 0.551027}, {0.199995, 0.386377, 0.554533}, {0.186132, 0.417256, 0.556682},
    {0.173302, 0.447386, 0.557850}, {0.161265, 0.477036, 0.558125}, {0.149668, 0.506440, 0.557329},
    {0.138415, 0.535767, 0.555090}, {0.128148, 0.565107, 0.550893}, {0.120875, 0.594465, 0.544158},
    {0.120325, 0.623765, 0.534308}, {0.130961, 0.652859, 0.520817}, {0.155378, 0.681539, 0.503240},
    {0.192974, 0.709556, 0.481231}, {0.241467, 0.736626, 0.454543}, {0.298636, 0.762445, 0.423019},
    {0.362859, 0.786695, 0.386589}, {0.432985, 0.809056, 0.345271}, {0.508094, 0.829231, 0.299221},
    {0.587266, 0.846982, 0.248871}, {0.669358, 0.862217, 0.195444}, {0.752867, 0.875089, 0.142650},
    {0.835913, 0.886110, 0.102462}, {0.916550, 0.896130, 0.100822}, {0.993248, 0.906157, 0.143936},
}};

}  // namespace

Color viridis(double t) {
  const double s = std::clamp(t, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const size_t k = std::min(static_cast<size_t>(s), kViridis.size() - 2);
  const double f = s - static_cast<double>(k);
  const auto& a = kViridis[k];
  const auto& b = kViridis[k + 1];
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

std::vector<Color> viridis_table(int n) {
  std::vector<Color> table;
  for (int k = 0; k < n; ++k) table.push_back(viridis(k / static_cast<double>(n - 1)));
  return table;
}

double ValueRange::normalise(double v) const {
  if (!(hi > lo)) return 0.5;
  return std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace vekta::render
