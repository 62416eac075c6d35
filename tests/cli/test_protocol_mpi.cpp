// `mpirun -n 2 vekta protocol` on tiny protocols (coarse mesh, a few steps per case): the ranks'
// curve table is bitwise the serial run's (same chain layout), and a rank killed mid-case loses
// only what a re-run (at another number of ranks) resumes, to the same table.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "io/h5file.hpp"
#include "run_vekta.hpp"

namespace fs = std::filesystem;

namespace {

using Result = vekta::testing::RunResult;

// `ranks` ranks of the binary: CI runs as root, which Open MPI refuses unless told;
// --oversubscribe: more ranks than cores. Under LeakSanitizer (scripts/sanitize.sh), Open MPI's
// leaks are suppressed by library (tests/lsan.supp), which needs the slow unwinder to see past
// its components (unloaded at MPI_Finalize, built without frame pointers); unused otherwise.
std::string mpirun(int ranks = 2) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
         "LSAN_OPTIONS=\"$LSAN_OPTIONS:fast_unwind_on_malloc=0\" " +
         std::string(VEKTA_MPIEXEC) + " -n " + std::to_string(ranks) + " --oversubscribe ";
}

/// Why these tests cannot run here ("" when they can): CMake's MPIEXEC_EXECUTABLE is not an
/// executable on this machine (Open MPI's mpirun is Debian's openmpi-bin).
std::string mpirun_missing() {
  const std::string path = VEKTA_MPIEXEC;
  if (!path.empty() && ::access(path.c_str(), X_OK) == 0) return "";
  return "no mpirun: CMake's MPIEXEC_EXECUTABLE is '" + path +
         "' (install openmpi-bin, scripts/setup.sh)";
}

Result run(const std::string& args, const fs::path& dir, const std::string& launcher = "") {
  return vekta::testing::run_vekta(args, dir, launcher);
}

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("vekta_mpi_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Every column of the curve table but wall_seconds (the cases' own wall times) is bit for bit
/// the same in the two curve files.
void expect_same_curve(const fs::path& a, const fs::path& b) {
  vekta::io::H5File fa(a.string(), vekta::io::H5File::Mode::read_only);
  vekta::io::H5File fb(b.string(), vekta::io::H5File::Mode::read_only);
  EXPECT_EQ(fa.attribute("/", "status"), "complete");
  EXPECT_EQ(fb.attribute("/", "status"), "complete");
  for (const char* column :
       {"shear_stress_Pa", "G_s_uN_per_m", "capillary_number", "viscosity_ratio", "swollen",
        "D_xy_mean", "D_xy_range", "EI_diffraction", "D_xy_p05", "D_xy_p95", "period_s",
        "tank_treading_Hz", "converged", "mesh_points"}) {
    const std::vector<double> x = fa.read_doubles(std::string("/curve/") + column);
    const std::vector<double> y = fb.read_doubles(std::string("/curve/") + column);
    ASSERT_EQ(x.size(), y.size()) << column;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0) << column;
  }
}

}  // namespace

// Two chains of two stresses each, on two ranks of two threads: a rank runs at most its share of
// the chains at once, so each takes one. stdout holds one JSON document (rank 0's), every case
// ran once, each started where the serial (one thread) run's did, and the curve is bitwise the
// same. A second run, on three ranks, reuses every case.
TEST(ProtocolMpi, TwoRanksGiveTheSerialCurveBitwise) {
  if (const std::string why = mpirun_missing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = temp_dir("two"), p = dir / "two.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [1.0, 1.5, 2.0, 3.0]\nchains = "
                      "2\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string args = "protocol " + p.string() + " --t-max 0.004 --json -o ";
  const Result serial = run(args + (dir / "serial.h5").string() + " --threads 1", dir);
  ASSERT_EQ(serial.code, 0) << serial.err;
  const Result ranks = run(args + (dir / "mpi.h5").string() + " --threads 2", dir, mpirun());
  ASSERT_EQ(ranks.code, 0) << ranks.err;
  EXPECT_NE(ranks.err.find("on 2 ranks of 2 threads"), std::string::npos) << ranks.err;
  EXPECT_NE(ranks.err.find("rank 0: case "), std::string::npos) << ranks.err;
  EXPECT_NE(ranks.err.find("rank 1: case "), std::string::npos) << ranks.err;
  const nlohmann::json a = nlohmann::json::parse(serial.out), b = nlohmann::json::parse(ranks.out);
  ASSERT_EQ(b["cases"].size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(b["cases"][k]["status"], "complete") << k;
    EXPECT_EQ(a["cases"][k]["start"], b["cases"][k]["start"]) << k;
  }
  EXPECT_EQ(b["cases"][1]["start"], "ramp from case 0");
  EXPECT_EQ(b["cases"][2]["start"], "rest");  // the second chain's first case
  expect_same_curve(dir / "serial.h5", dir / "mpi.h5");
  const Result again = run(args + (dir / "mpi.h5").string() + " --threads 1", dir, mpirun(3));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("on 3 ranks of 1 threads"), std::string::npos) << again.err;
  const nlohmann::json reused = nlohmann::json::parse(again.out);  // must outlive the loop
  for (const auto& c : reused["cases"]) EXPECT_EQ(c["status"], "reused");
  expect_same_curve(dir / "serial.h5", dir / "mpi.h5");
  fs::remove_all(dir);
}

// One ramp (chains = 1) on two ranks: it is cut into two chains, and the curve is the serial
// run's with [sweep] chains = 2.
TEST(ProtocolMpi, MoreRanksThanChainsCutTheRampAsMoreChainsWould) {
  if (const std::string why = mpirun_missing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = temp_dir("split"), p = dir / "one.toml", q = dir / "two.toml";
  const std::string sweep = "[sweep]\nshear_stress_Pa = [1.0, 1.5, 2.0]\n";
  std::ofstream(p) << sweep << "[accuracy]\nD_xy_abs_tol = 0.05\n";
  std::ofstream(q) << sweep << "chains = 2\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string tail = " --t-max 0.004 --json --threads 1";
  const Result serial =
      run("protocol " + q.string() + " -o " + (dir / "serial.h5").string() + tail, dir);
  ASSERT_EQ(serial.code, 0) << serial.err;
  const Result ranks =
      run("protocol " + p.string() + " -o " + (dir / "mpi.h5").string() + tail, dir, mpirun());
  ASSERT_EQ(ranks.code, 0) << ranks.err;
  EXPECT_NE(ranks.err.find("as [sweep] chains = 2 would"), std::string::npos) << ranks.err;
  const nlohmann::json b = nlohmann::json::parse(ranks.out);
  EXPECT_EQ(b["cases"][1]["start"], "ramp from case 0");
  EXPECT_EQ(b["cases"][2]["start"], "rest");
  expect_same_curve(dir / "serial.h5", dir / "mpi.h5");
  fs::remove_all(dir);
}

// A rheoscope population (2 G_s nodes x 2 geometries at one stress: four one-case chains) on
// two ranks: rank 0 samples the cells from every rank's frames, bitwise as the serial run does.
TEST(ProtocolMpi, RheoscopeSamplesTheSerialPopulation) {
  if (const std::string why = mpirun_missing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = temp_dir("rheo"), p = dir / "rheo.toml";
  std::ofstream(p)
      << "[protocol]\ninstrument = \"rheoscope\"\n"
         "[cell]\ngeometry = [\"normal\", \"swollen\"]\nG_s_uN_per_m = 2.43\n"
         "[sweep]\nshear_stress_Pa = [3.0]\n[accuracy]\nD_xy_abs_tol = 0.05\n"
         "[rheoscope]\ncells = 50\nG_s_cv = 0.3\nG_s_nodes = 2\nswollen_fraction = 0.5\n";
  const std::string tail = " --t-max 0.004 --json --threads 1";
  const Result serial =
      run("protocol " + p.string() + " -o " + (dir / "serial.h5").string() + tail, dir);
  ASSERT_EQ(serial.code, 0) << serial.err;
  const Result ranks =
      run("protocol " + p.string() + " -o " + (dir / "mpi.h5").string() + tail, dir, mpirun());
  ASSERT_EQ(ranks.code, 0) << ranks.err;
  EXPECT_NE(ranks.err.find("rank 1: case "), std::string::npos) << ranks.err;
  expect_same_curve(dir / "serial.h5", dir / "mpi.h5");
  vekta::io::H5File fa((dir / "serial.h5").string(), vekta::io::H5File::Mode::read_only);
  vekta::io::H5File fb((dir / "mpi.h5").string(), vekta::io::H5File::Mode::read_only);
  for (const char* dataset :
       {"/rheoscope/D_xy_mean", "/rheoscope/D_xy_sd", "/rheoscope/stress_000/samples"}) {
    const std::vector<double> x = fa.read_doubles(dataset), y = fb.read_doubles(dataset);
    ASSERT_EQ(x.size(), y.size()) << dataset;
    ASSERT_FALSE(x.empty()) << dataset;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0) << dataset;
  }
  fs::remove_all(dir);
}

// A bad input found by a rank ends every rank with exit 2 and names the file.
TEST(ProtocolMpi, CaseFileOfAnotherProtocolExitsTwoOnEveryRank) {
  if (const std::string why = mpirun_missing(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = temp_dir("stale"), p = dir / "a.toml", q = dir / "b.toml";
  std::ofstream(p)
      << "[sweep]\nshear_stress_Pa = [1.0, 2.0]\nchains = 2\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  std::ofstream(q)
      << "[sweep]\nshear_stress_Pa = [1.0, 3.0]\nchains = 2\n[accuracy]\nD_xy_abs_tol = 0.05\n";
  const std::string out =
      " -o " + (dir / "stale.h5").string() + " --t-max 0.004 --quiet --threads 1";
  ASSERT_EQ(run("protocol " + p.string() + out, dir).code, 0);
  const Result r = run("protocol " + q.string() + out, dir, mpirun());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("stale.h5.cases/case_001.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another protocol"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

namespace {

/// The pid of the `vekta` process of MPI rank `rank` whose command line mentions `marker`, or 0.
pid_t rank_pid(int rank, const std::string& marker) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = slurp(e.path() / "cmdline"), environ = slurp(e.path() / "environ");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(VEKTA_BINARY) == std::string::npos ||
        cmdline.find(marker) == std::string::npos)
      continue;
    for (size_t at = 0; at < environ.size(); at = environ.find('\0', at) + 1) {
      if (environ.compare(at, want.size() + 1, want + '\0') == 0)
        return static_cast<pid_t>(std::stoi(name));
      if (environ.find('\0', at) == std::string::npos) break;
    }
  }
  return 0;
}

/// The time of the last checkpoint of a case file that another process is writing: its flushed
/// state, read without HDF5's file lock (the writer holds it); -1 while unreadable.
/// The read runs in a forked child that leaves by _exit: a file caught half written looks
/// corrupt to HDF5, and HDF5 1.10 leaks on some of the error paths that parse corrupt metadata
/// (HDFGroup/hdf5 PR 3435, issue 6386), which LeakSanitizer then reported in this test process
/// now and then under load. The child's leaks end with it, unchecked. A child that has not
/// answered within 30 s is killed and counts as unreadable. (The test process itself opens the
/// case file only once its writer is dead.)
double flushed_checkpoint_time(const fs::path& file) {
  if (!fs::exists(file)) return -1.0;
  int fds[2];
  if (::pipe(fds) != 0) return -1.0;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    double t = -1.0;
    try {
      const vekta::io::H5File h5(file.string(), vekta::io::H5File::Mode::read_only);
      t = h5.read_doubles("/checkpoint/scalars").at(0);
    } catch (const std::exception&) {
      t = -1.0;
    }
    const bool written = ::write(fds[1], &t, sizeof t) == static_cast<ssize_t>(sizeof t);
    ::_exit(written ? 0 : 1);
  }
  ::close(fds[1]);
  double t = -1.0;
  if (pid > 0) {
    pollfd ready{fds[0], POLLIN, 0};
    int n;
    do n = ::poll(&ready, 1, 30000);
    while (n < 0 && errno == EINTR);
    ssize_t got = -1;
    if (n > 0) {
      do got = ::read(fds[0], &t, sizeof t);
      while (got < 0 && errno == EINTR);
    } else {
      ::kill(pid, SIGKILL);
    }
    if (got != static_cast<ssize_t>(sizeof t)) t = -1.0;
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  ::close(fds[0]);
  return t;
}

}  // namespace

// One ramp of three stresses in two chains, cases 0-1 and 2, on mesh (10,5) capped at t = 3.5,
// so that every case checkpoints once, at t = 2. The rank running cases 0-1 is killed (SIGKILL)
// in case 1 after that checkpoint, once the other rank has finished case 2: mpirun ends the job
// and no curve is written. (A case still running on another rank would be checkpointed on
// mpirun's SIGTERM wherever it stood and resume as after Ctrl-C, equal to tolerance, not bit for
// bit: the other rank waits here so that the table can be compared exactly.) A serial re-run
// reuses cases 0 and 2, resumes case 1 from t = 2 and gives the uninterrupted run's table.
TEST(ProtocolMpi, RankKilledMidCaseThenRerunGivesTheSameTable) {
  if (const std::string why = mpirun_missing(); !why.empty()) GTEST_SKIP() << why;
  ::setenv("HDF5_USE_FILE_LOCKING", "FALSE", 1);  // this test peeks at a case file being written
  const fs::path dir = temp_dir("kill"), p = dir / "kill.toml";
  std::ofstream(p) << "[sweep]\nshear_stress_Pa = [2.0, 2.5, 3.0]\nchains = "
                      "2\n[accuracy]\nD_xy_abs_tol = 0.015\n";
  // Results do not depend on the threads: the serial runs use both chains' worth.
  const std::string tail = " --t-max 3.5 --json --threads 1",
                    serial = " --t-max 3.5 --json --threads 2";
  const Result full =
      run("protocol " + p.string() + " -o " + (dir / "full.h5").string() + serial, dir);
  ASSERT_EQ(full.code, 0) << full.err;
  const nlohmann::json a = nlohmann::json::parse(full.out);
  for (const auto& c : a["cases"]) ASSERT_EQ(c["status"], "complete") << c["failure"];

  const fs::path killed = dir / "killed.h5", err = dir / "mpi_err.txt", rc = dir / "mpi_rc.txt";
  const fs::path victim_file = dir / "killed.h5.cases" / "case_001.h5";
  ASSERT_EQ(std::system(("(" + mpirun() + VEKTA_BINARY + " protocol " + p.string() + " -o " +
                         killed.string() + tail + " >/dev/null 2>" + err.string() +
                         " </dev/null; echo $? >" + rc.string() + ".tmp; mv " + rc.string() +
                         ".tmp " + rc.string() + ") &")
                            .c_str()),
            0);
  // A cap for a hang only: on the loaded 2-core machine the whole test once took 6 min.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(900);
  int victim = -1;  // the rank that ran case 0 and so runs case 1
  bool sent = false;
  while (!fs::exists(rc) && std::chrono::steady_clock::now() < deadline) {
    const std::string log = slurp(err);
    for (int rank : {0, 1})
      if (log.find("rank " + std::to_string(rank) + ": case 1/3 ") != std::string::npos)
        victim = rank;
    const bool other_waits = log.find(": case 3/3 ") != std::string::npos;
    if (!sent && victim >= 0 && other_waits && flushed_checkpoint_time(victim_file) >= 2.0) {
      const pid_t pid = rank_pid(victim, killed.string());
      ASSERT_GT(pid, 0);
      ASSERT_EQ(::kill(pid, SIGKILL), 0);
      sent = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(rc)) << "mpirun did not end";
  const std::string mpi_err = slurp(err);
  ASSERT_TRUE(sent) << "case 1 ended before the kill:\n" << mpi_err;
  ::unsetenv("HDF5_USE_FILE_LOCKING");
  EXPECT_NE(std::stoi(slurp(rc)), 0) << mpi_err;
  EXPECT_FALSE(fs::exists(killed)) << "no curve table without every rank's results";
  // Rank 0 deals the chains and so knows what is left, unless it is the one killed.
  if (victim == 1) {
    EXPECT_NE(mpi_err.find("unfinished cases: 2 of 3 ("), std::string::npos) << mpi_err;
  }
  {
    vekta::io::H5File h5(victim_file.string(), vekta::io::H5File::Mode::read_only);
    EXPECT_EQ(h5.attribute("/", "status"), "incomplete");
    EXPECT_DOUBLE_EQ(h5.read_doubles("/checkpoint/scalars")[0], 2.0);  // where the re-run resumes
  }

  const Result rerun = run("protocol " + p.string() + " -o " + killed.string() + serial, dir);
  ASSERT_EQ(rerun.code, 0) << rerun.err;
  const nlohmann::json b = nlohmann::json::parse(rerun.out);
  EXPECT_EQ(b["cases"][0]["status"], "reused");
  EXPECT_EQ(b["cases"][1]["status"], "complete");  // resumed from its checkpoint
  EXPECT_EQ(b["cases"][2]["status"], "reused");
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(a["cases"][k]["start"], b["cases"][k]["start"]) << k;
  EXPECT_EQ(b["cases"][1]["start"], "ramp from case 0");  // known to the resumed case from its file
  expect_same_curve(dir / "full.h5", killed);
  fs::remove_all(dir);
}
