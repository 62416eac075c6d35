#include "cli/protocol.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/case_images.hpp"
#include "cli/export.hpp"
#include "core/errors.hpp"
#include "instrument/curve_table.hpp"
#include "instrument/mpi_context.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"
#include "io/h5file.hpp"

namespace vekta::cli {

namespace {

/// One image pair per case: STEM_xy.png and STEM_3d.png beside the case file (cli/case_images.hpp).
void write_case_images(const instrument::CaseResult& r) {
  render_case_images(r.run_file, r.steady.t_start, r.run_file.substr(0, r.run_file.size() - 3));
}

}  // namespace

bool launched_by_mpirun() {
  return instrument::mpi::launched();
}

int exit_after_error(int code) {
  return instrument::mpi::Session::abort_if_active(code);
}

int run_protocol_command(const ProtocolOptions& opt) {
  const instrument::ProtocolConfig protocol = instrument::load_protocol(opt.protocol_path);
  if (protocol.output.images && !kHaveRenderer)
    throw InputError(opt.protocol_path, "[output] images", "true",
                     "this build has no renderer (VEKTA_BUILD_RENDER=OFF): set images = false");
  // Under mpirun every rank runs this; rank 0 alone writes the curve, the XDMF and the images
  // and prints, and every rank returns the same exit code (each has every case's result).
  std::optional<instrument::mpi::Session> mpi;
  if (instrument::mpi::launched()) mpi.emplace();
  const bool root = !mpi || mpi->rank() == 0;
  instrument::ProtocolRunOptions ro;
  ro.output_path = opt.output_path;
  ro.threads = opt.threads;
  ro.quiet = opt.quiet;  // progress goes to stderr, so --json alone keeps it
  ro.t_max = opt.t_max;
  ro.ramp = !opt.no_ramp;
  ro.seeds = opt.seeds;
  ro.interrupted = opt.interrupted;
  ro.mpi = mpi ? &*mpi : nullptr;
  const std::vector<instrument::CaseResult> results = instrument::run_protocol(protocol, ro);
  bool failed = false, interrupted = false;
  for (const instrument::CaseResult& r : results) {
    failed = failed || r.status == instrument::CaseStatus::failed;
    interrupted = interrupted || r.status == instrument::CaseStatus::interrupted;
  }
  const int code = failed ? kExitNumerical : interrupted ? kExitInterrupted : kExitOk;
  if (!root) return code;

  if (protocol.output.images)
    for (const instrument::CaseResult& r : results)
      if (instrument::has_result(r.status)) write_case_images(r);

  nlohmann::json cases = nlohmann::json::array();
  for (const instrument::CaseResult& r : results) {
    const std::string xdmf =
        std::filesystem::exists(r.run_file) ? write_xdmf_after_run(r.run_file) : "";
    nlohmann::json c = instrument::curve_row_json(instrument::curve_row(r));
    c.update({{"geometry", instrument::to_string(r.c.geometry)},
              {"regime", analysis::to_string(r.steady.regime)},
              {"status", instrument::to_string(r.status)},
              {"failure", r.failure},
              {"mesh",
               {{"elements", r.resolution.elements},
                {"points", r.resolution.points},
                {"reason", r.mesh_reason}}},
              {"hinge_penalty", instrument::case_hinge_penalty(protocol, r.c.capillary_number)},
              {"start", r.start},
              {"run_file", r.run_file},
              {"xdmf", xdmf}});
    cases.push_back(std::move(c));
  }
  nlohmann::json rheoscope = nlohmann::json::array();
  for (const instrument::RheoscopeReading& r : instrument::rheoscope_readings(protocol, results)) {
    const instrument::RheoscopeDistribution& d = r.distribution;
    rheoscope.push_back({{"shear_stress_Pa", r.shear_stress_Pa},
                         {"converged", r.converged},
                         {"cells", d.cells},
                         {"D_xy_mean", d.mean},
                         {"D_xy_sd", d.sd},
                         {"interval_2sd", {d.mean - 2 * d.sd, d.mean + 2 * d.sd}},
                         {"interval_2sd_width", 4 * d.sd},
                         {"percentiles_2_5_97_5", {d.p025, d.p975}},
                         {"D_xy_min", d.min},
                         {"D_xy_max", d.max},
                         {"histogram", {{"bin_edges", d.bin_edges}, {"counts", d.counts}}}});
    if (!opt.json && !opt.quiet)
      std::printf(
          "rheoscope %.4g Pa: %d cells, D_xy %.4f +- %.4f (SD); 2-SD interval [%.4f, %.4f], width "
          "%.4f; "
          "2.5-97.5 %% [%.4f, %.4f]%s\n",
          r.shear_stress_Pa, d.cells, d.mean, d.sd, d.mean - 2 * d.sd, d.mean + 2 * d.sd, 4 * d.sd,
          d.p025, d.p975,
          r.converged ? "" : " (not converged: a case stopped before its periodic state)");
  }
  const std::string status = failed ? "failed" : interrupted ? "interrupted" : "complete";
  if (opt.json) {
    nlohmann::json j{{"status", status}, {"output", opt.output_path}, {"cases", cases}};
    if (protocol.instrument == instrument::InstrumentKind::rheoscope) j["rheoscope"] = rheoscope;
    std::cout << j.dump(2) << "\n";
  } else if (!opt.quiet) {
    std::cout << "vekta protocol " << protocol.name << ": " << results.size() << " cases, "
              << status << "; curve in " << opt.output_path << "\n";
  }
  return code;
}

}  // namespace vekta::cli
