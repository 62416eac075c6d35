// XDMF beside results files: the quad table on its own, then a real run read back through its
// XDMF by meshio (Debian's python3-meshio), frame by frame, against h5py.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "geometry/surface_mesh.hpp"
#include "geometry/topology.hpp"
#include "io/xdmf.hpp"
#include "run_vekta.hpp"

namespace fs = std::filesystem;

TEST(GllQuadrilaterals, CoverEveryNodeWithOutwardQuadsOnTheSphere) {
  for (const int ne : {6, 10, 14}) {
    const int nb = 5;
    const vekta::geometry::SurfaceMesh mesh(vekta::geometry::Topology::with_elements(ne), nb);
    const std::vector<int> q = vekta::io::gll_quadrilaterals(ne, nb);
    ASSERT_EQ(q.size(), static_cast<size_t>(4 * ne * (nb - 1) * (nb - 1)));
    const Eigen::Matrix3Xd& x = mesh.unit_sphere_nodes();
    std::set<int> used(q.begin(), q.end());
    EXPECT_EQ(used.size(), static_cast<size_t>(mesh.n_nodes()));
    EXPECT_EQ(*used.begin(), 0);
    EXPECT_EQ(*used.rbegin(), mesh.n_nodes() - 1);
    for (size_t k = 0; k < q.size(); k += 4) {
      // Normal from the diagonals: outward on the unit sphere for a counter-clockwise quad.
      const Eigen::Vector3d n =
          (x.col(q[k + 2]) - x.col(q[k])).cross(x.col(q[k + 3]) - x.col(q[k + 1]));
      const Eigen::Vector3d c =
          0.25 * (x.col(q[k]) + x.col(q[k + 1]) + x.col(q[k + 2]) + x.col(q[k + 3]));
      EXPECT_GT(n.normalized().dot(c.normalized()), 0.9) << "N_E " << ne << ", quad " << k / 4;
    }
  }
}

namespace {

using Result = vekta::testing::RunResult;
Result run(const std::string& args, const fs::path& dir) {
  return vekta::testing::run_vekta(args, dir);
}

class XdmfExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vekta_xdmf_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // One OpenMP thread: ctest runs tests side by side on the CI's 2 cores, and an
    // oversubscribed OpenMP team spins (4x slower measured).
    ::setenv("OMP_NUM_THREADS", "1", 1);
    // An erythrocyte on the coarse mesh (10,4) over a short time: 5 frames with every field.
    std::ofstream(dir_ / "scene.toml")
        << "[cell]\nshape = \"biconcave\"\n[flow]\ncapillary_number = 1.5\n"
           "[mesh]\nelements = 10\npoints = 4\n"
           "[time]\nt_end = 0.1\nscheme = \"adaptive\"\n"
           "[output]\nframe_interval = 0.025\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// meshio's reading of the run's XDMF, compared with h5py (tests/io/read_xdmf_meshio.py).
  nlohmann::json read_with_meshio(const fs::path& xdmf, const fs::path& h5) const {
    const std::string cmd = std::string(VEKTA_PYTHON) + " " + VEKTA_SOURCE_DIR +
                            "/tests/io/read_xdmf_meshio.py " + xdmf.string() + " " + h5.string() +
                            " >" + (dir_ / "meshio.json").string() + " 2>" +
                            (dir_ / "meshio.err").string();
    const int rc = std::system(cmd.c_str());
    std::ifstream err(dir_ / "meshio.err");
    std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    EXPECT_EQ(rc, 0) << msg;
    std::ifstream in(dir_ / "meshio.json");
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
};

}  // namespace

TEST_F(XdmfExport, MeshioReadsEveryFrameOfARunAsStoredInTheRunFile) {
  const Result r = run("simulate " + (dir_ / "scene.toml").string() + " -o " +
                           (dir_ / "run.h5").string() + " --json --quiet",
                       dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  ASSERT_EQ(summary["xdmf"], (dir_ / "run.xdmf").string());  // written at the end of the run
  const nlohmann::json m = read_with_meshio(dir_ / "run.xdmf", dir_ / "run.h5");
  EXPECT_EQ(m["points"], 10 * 4 * 4);
  EXPECT_EQ(m["cells"], 10 * 3 * 3);
  EXPECT_EQ(m["cell_types"], nlohmann::json::array({"quad"}));
  EXPECT_EQ(m["x_max_abs_diff"].get<double>(), 0.0);
  ASSERT_EQ(m["steps"], 5);
  EXPECT_EQ(m["times"], m["frames_t"]);
  for (const char* name : {"tension_max", "tension_min", "area_dilation", "prestress"}) {
    ASSERT_TRUE(m["field_max_abs_diff"].contains(name)) << name;
    EXPECT_EQ(m["field_max_abs_diff"][name].get<double>(), 0.0) << name;
  }
  for (const char* name : {"x", "tension_max", "tension_min", "area_dilation"})
    EXPECT_TRUE(m["virtual"][name].get<bool>()) << name << " is not a view of /frames";
  EXPECT_EQ(m["prestress_storage_bytes"], 0);
}

TEST_F(XdmfExport, ExportCommandWritesItForAnExistingFileAndRejectsOthers) {
  ASSERT_EQ(run("simulate " + (dir_ / "scene.toml").string() + " -o " + (dir_ / "run.h5").string() +
                    " --quiet",
                dir_)
                .code,
            0);
  fs::remove(dir_ / "run.xdmf");
  const auto size_before = fs::file_size(dir_ / "run.h5");
  const Result e = run("export " + (dir_ / "run.h5").string() + " --json", dir_);
  ASSERT_EQ(e.code, 0) << e.err;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  ASSERT_EQ(j["files"].size(), 1u);
  EXPECT_EQ(j["files"][0]["frames"], 5);
  EXPECT_TRUE(fs::exists(dir_ / "run.xdmf"));
  // A second export replaces the views (no frame data copied): the file grows by metadata only,
  // less than one frame of /frames/x (160 nodes x 3 x 8 bytes).
  EXPECT_LT(fs::file_size(dir_ / "run.h5") - size_before, 160u * 3u * 8u);
  EXPECT_EQ(read_with_meshio(dir_ / "run.xdmf", dir_ / "run.h5")["steps"], 5);

  const Result missing = run("export " + (dir_ / "nothing.h5").string(), dir_);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nothing.h5"), std::string::npos) << missing.err;
  std::ofstream(dir_ / "text.h5") << "not HDF5\n";
  const Result text = run("export " + (dir_ / "text.h5").string(), dir_);
  EXPECT_EQ(text.code, 2);
  EXPECT_NE(text.err.find("text.h5"), std::string::npos) << text.err;
}
