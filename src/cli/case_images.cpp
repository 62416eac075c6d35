#include "cli/case_images.hpp"

#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "io/h5file.hpp"
#ifdef VEKTA_HAVE_RENDER
#include "render/render_command.hpp"
#include "render/results_file.hpp"
#endif

namespace vekta::cli {

double time_of_max_D_xy(const std::string& run_file, double t_start) {
  const io::H5File h5(run_file, io::H5File::Mode::read_only);
  const std::vector<double> t = h5.read_doubles("/timeseries/t"),
                            d = h5.read_doubles("/timeseries/D_xy");
  if (t.empty() || t.size() != d.size())
    throw InputError(run_file, "/timeseries/D_xy", "",
                     "empty, or its length differs from /timeseries/t");
  size_t best = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_start && (t[best] < t_start || d[k] > d[best])) best = k;
  return t[best];
}

CaseImages render_case_images(const std::string& run_file, double t_start, const std::string& stem,
                              const std::string& size) {
#ifdef VEKTA_HAVE_RENDER
  const render::RunFile run(run_file);
  const int frame = run.frame_at_time(time_of_max_D_xy(run_file, t_start));
  CaseImages out{run.times()[static_cast<size_t>(frame)], stem + "_xy.png", stem + "_3d.png"};
  render::RenderOptions ro;
  ro.input = run_file;
  ro.frame = frame;
  ro.size = size;
  ro.view = "xy";
  ro.output = out.xy_png;
  if (render::run_render(ro) != 0)
    throw std::runtime_error("the renderer could not start (OSMesa or font)");
  ro.view = "3d";
  ro.color = "tension_max";
  ro.output = out.three_d_png;
  if (render::run_render(ro) != 0)
    throw std::runtime_error("the renderer could not start (OSMesa or font)");
  return out;
#else
  (void)t_start, (void)stem, (void)size;
  throw InputError(run_file, "images", "", "this build has no renderer (VEKTA_BUILD_RENDER=OFF)");
#endif
}

}  // namespace vekta::cli
