#include "render/render_command.hpp"

#include <iostream>
#include <regex>

#include "core/errors.hpp"
#include "render/render_error.hpp"
#include "render/views.hpp"

namespace vekta::render {

CLI::App* add_render_subcommand(CLI::App& app, RenderOptions& opt) {
  CLI::App* cmd = app.add_subcommand("render", "Draw a results file as a PNG picture (OSMesa)");
  cmd->add_option("run", opt.input, "Results file (HDF5) of vekta simulate")->required();
  cmd->add_option("-o,--output", opt.output, "Picture (PNG)")->required();
  auto* t = cmd->add_option("--time", opt.time, "The frame nearest to this time (1/G)");
  auto* k = cmd->add_option("--frame", opt.frame, "Frame index, from 0 (default: the last)");
  auto* ks = cmd->add_option("--frames", opt.frames, "Montage frames K1:K2[:step], K2 included");
  t->excludes(k)->excludes(ks);
  k->excludes(ks);
  cmd->add_option("--view", opt.view, "3d | xy | xz | montage | diffraction");
  cmd->add_option("--tile-view", opt.tile_view, "Montage tiles: 3d | xy | xz");
  cmd->add_option("--color", opt.color,
                  "none | tension_max | tension_min | area_dilation | prestress");
  cmd->add_option("--size", opt.size, "Picture size WxH in pixels");
  cmd->add_option("--azimuth", opt.azimuth_deg, "3-D camera azimuth about z from +x (deg)");
  cmd->add_option("--elevation", opt.elevation_deg, "3-D camera elevation (deg, |e| < 90)");
  cmd->add_option("--distance", opt.distance, "3-D camera distance (solver unit; 0: automatic)");
  cmd->add_option("--samples", opt.samples, "Parametric cells per element edge");
  return cmd;
}

namespace {

InputError bad_option(const std::string& key, const std::string& value, const std::string& why) {
  return InputError("command line", key, value, why);
}

std::pair<int, int> parse_size(const std::string& s) {
  std::smatch m;
  if (!std::regex_match(s, m, std::regex(R"((\d{1,5})x(\d{1,5}))")))
    throw bad_option("--size", s, "expected WxH, e.g. 1024x1024");
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < 64 || h < 64 || w > 8192 || h > 8192)
    throw bad_option("--size", s, "width and height must lie in [64, 8192]");
  return {w, h};
}

void check_frame(const RunFile& run, int k, const std::string& key) {
  if (k < 0 || k >= run.n_frames())
    throw InputError(
        run.path(), key, std::to_string(k),
        "frame out of range: the run has frames 0.." + std::to_string(run.n_frames() - 1));
}

std::vector<int> parse_frames(const RunFile& run, const std::string& spec) {
  std::smatch m;
  if (!std::regex_match(spec, m, std::regex(R"((\d+):(\d+)(?::(\d+))?)")))
    throw bad_option("--frames", spec, "expected K1:K2 or K1:K2:step");
  const int k1 = std::stoi(m[1]), k2 = std::stoi(m[2]), step = m[3].matched ? std::stoi(m[3]) : 1;
  if (step < 1 || k2 < k1) throw bad_option("--frames", spec, "need K1 <= K2 and step >= 1");
  check_frame(run, k1, "--frames");
  check_frame(run, k2, "--frames");
  std::vector<int> out;
  for (int k = k1; k <= k2; k += step) out.push_back(k);
  if (out.size() > 64) throw bad_option("--frames", spec, "at most 64 frames in a montage");
  return out;
}

/// Up to 9 frames evenly spaced over the run, first and last included.
std::vector<int> default_montage(int n_frames) {
  const int n = std::min(n_frames, 9);
  std::vector<int> out;
  for (int k = 0; k < n; ++k) out.push_back(n == 1 ? 0 : k * (n_frames - 1) / (n - 1));
  return out;
}

std::vector<int> select_frames(const RunFile& run, const RenderOptions& opt, View view) {
  if (view == View::montage) {
    if (opt.time || opt.frame)
      throw bad_option("--view", "montage", "takes --frames, not --time or --frame");
    return opt.frames.empty() ? default_montage(run.n_frames()) : parse_frames(run, opt.frames);
  }
  if (!opt.frames.empty()) throw bad_option("--frames", opt.frames, "needs --view montage");
  if (opt.time) return {run.frame_at_time(*opt.time)};
  if (opt.frame) {
    check_frame(run, *opt.frame, "--frame");
    return {*opt.frame};
  }
  return {run.n_frames() - 1};
}

ViewSettings settings_from(const RenderOptions& opt) {
  ViewSettings s;
  s.view = names::value_of(kViewNames, opt.view, "command line", "--view");
  s.tile_view =
      names::find(kViewNames, opt.tile_view).value_or(View::montage);  // montage: rejected below
  if (s.tile_view != View::three_d && s.tile_view != View::xy && s.tile_view != View::xz)
    throw bad_option("--tile-view", opt.tile_view, "use 3d, xy or xz");
  s.color = names::value_of(kColorFieldNames, opt.color, "command line", "--color");
  std::tie(s.width, s.height) = parse_size(opt.size);
  s.supersample = std::max(s.width, s.height) <= 4096 ? 2 : 1;
  if (!(std::abs(opt.elevation_deg) < 89.0))
    throw bad_option("--elevation", std::to_string(opt.elevation_deg), "must lie in (-89, 89)");
  if (!(opt.distance >= 0.0))
    throw bad_option("--distance", std::to_string(opt.distance), "must be >= 0");
  if (opt.samples < 2 || opt.samples > 128)
    throw bad_option("--samples", std::to_string(opt.samples), "must lie in [2, 128]");
  s.orbit = {opt.azimuth_deg, opt.elevation_deg, opt.distance, s.orbit.fovy_deg};
  s.samples = opt.samples;
  return s;
}

}  // namespace

int run_render(const RenderOptions& opt) {
  const ViewSettings s = settings_from(opt);
  const RunFile run(opt.input);
  const std::vector<int> frames = select_frames(run, opt, s.view);
  std::optional<Image> picture;
  try {
    picture = render_picture(run, frames, s);
  } catch (const RenderError& e) {
    std::cerr << "vekta: error: " << e.what() << "\n";
    return 1;
  }
  try {
    write_png(*picture, opt.output);
  } catch (const std::runtime_error& e) {
    throw InputError(opt.output, "-o", "", e.what());  // no such directory, no permission
  }
  return 0;
}

}  // namespace vekta::render
