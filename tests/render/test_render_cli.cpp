// Runs the real `vekta render` on results files written here in the layout of
// docs/results-format.md.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "geometry/reference_shape.hpp"
#include "io/h5file.hpp"

namespace fs = std::filesystem;
namespace vg = vekta::geometry;

namespace {

struct RunResult {
  int exit_code;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Three frames of an erythrocyte turning about y, with tension_max = x at every node when
/// `with_tension`. Shapes: /frames/x (3, 10, 8, 8, 3), /frames/tension_max (3, 10, 8, 8).
void write_run(const fs::path& path, bool with_tension) {
  const vg::SurfaceMesh mesh(vg::Topology::with_elements(10), 8);
  const vg::ReferenceShape rbc = vg::ReferenceShape::erythrocyte(
      vg::ShapeKind::biconcave, vekta::units::ErythrocyteLength::R0);
  std::vector<double> t{0.0, 0.5, 1.0}, x, tension;
  for (double ti : t) {
    const Eigen::Matrix3Xd xf =
        vg::place_shape(mesh, rbc, vg::tilt_in_shear_plane(20.0 + 20.0 * ti));
    x.insert(x.end(), xf.data(), xf.data() + xf.size());
    for (int k = 0; k < xf.cols(); ++k) tension.push_back(xf(0, k));
  }
  vekta::io::H5File h5(path.string(), vekta::io::H5File::Mode::create);
  h5.write_scalar("/mesh/n_elements", 10);
  h5.write_scalar("/mesh/n_b", 8);
  h5.write_scalar("/mesh/length_to_R0", 1.0);
  h5.write_scalar("/units/R0_um", 3.91);
  h5.write_doubles("/frames/t", t.data(), {3});
  h5.write_doubles("/frames/x", x.data(), {3, 10, 8, 8, 3});
  if (with_tension) h5.write_doubles("/frames/tension_max", tension.data(), {3, 10, 8, 8});
}

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vekta_render_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    run_ = dir_ / "run.h5";
    write_run(run_, true);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& args) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = std::string(VEKTA_BINARY) + " render " + args + " >/dev/null 2>" +
                            err.string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
  }

  fs::path dir_, run_;
};

}  // namespace

TEST_F(RenderCli, SameInputGivesIdenticalBytes) {
  for (const char* view : {"3d", "xy", "xz", "diffraction"}) {
    const fs::path a = dir_ / "a.png", b = dir_ / "b.png";
    const std::string args =
        run_.string() + " --view " + view + " --color tension_max --size 256x256 -o ";
    ASSERT_EQ(run(args + a.string()).exit_code, 0) << view;
    ASSERT_EQ(run(args + b.string()).exit_code, 0) << view;
    const std::string pa = slurp(a);
    EXPECT_GT(pa.size(), 1000u) << view;
    EXPECT_EQ(pa.substr(1, 3), "PNG");
    EXPECT_TRUE(pa == slurp(b)) << view << ": two renders differ";
  }
}

TEST_F(RenderCli, MontageOfFramesIsWritten) {
  const fs::path out = dir_ / "m.png";
  const RunResult r =
      run(run_.string() + " --view montage --frames 0:2 --size 300x200 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(out), 1000u);
}

TEST_F(RenderCli, MissingFileIsBadInput) {
  const RunResult r = run((dir_ / "absent.h5").string() + " -o " + (dir_ / "o.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such results file"), std::string::npos) << r.err;
}

TEST_F(RenderCli, UnknownViewIsBadInput) {
  const RunResult r = run(run_.string() + " --view yz -o " + (dir_ / "o.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--view = yz"), std::string::npos) << r.err;
}

TEST_F(RenderCli, FrameOrTimeOutsideTheRunIsBadInput) {
  const RunResult f = run(run_.string() + " --frame 3 -o " + (dir_ / "o.png").string());
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("frames 0..2"), std::string::npos) << f.err;
  const RunResult t = run(run_.string() + " --time 7.5 -o " + (dir_ / "o.png").string());
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("--time = 7.5"), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(dir_ / "o.png"));
}

TEST_F(RenderCli, AbsentFieldNamesFileAndField) {
  const fs::path bare = dir_ / "bare.h5";
  write_run(bare, false);
  const RunResult r = run(bare.string() + " --color tension_max -o " + (dir_ / "o.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bare.h5: /frames/tension_max"), std::string::npos) << r.err;
  const RunResult p = run(bare.string() + " --color prestress -o " + (dir_ / "o.png").string());
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("/timeseries/t"), std::string::npos) << p.err;
}
