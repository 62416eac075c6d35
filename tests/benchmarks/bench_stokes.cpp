// Throughput of the Stokes BIE solver (docs/performance.md). Run:
//   build/tests/benchmarks/bench_stokes --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "geometry/build.hpp"
#include "geometry/surface_geometry.hpp"
#include "stokes/bie_solver.hpp"

using namespace vekta;

namespace {

struct Cloud {
  stokes::RowMatrix x, g, u;
  explicit Cloud(Eigen::Index n) : x(3, n), g(3, n), u(3, n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (Eigen::Index q = 0; q < n; ++q)
      for (int c = 0; c < 3; ++c) x(c, q) = d(rng), g(c, q) = d(rng), u(c, q) = d(rng);
  }
  stokes::Soa3 soa(const stokes::RowMatrix& m) const { return {{m.row(0).data(), m.row(1).data(), m.row(2).data()}}; }
};

// One thread: interactions (target, source) per second of the branch-free far-field kernels.
void BM_FarStokeslet(benchmark::State& state) {
  const Cloud c(1440);
  const Eigen::Vector3d x0(2.0, 0.1, 0.3);
  for (auto _ : state) benchmark::DoNotOptimize(stokes::stokeslet_sum(c.soa(c.x), c.soa(c.g), 1440, x0));
  state.counters["interactions/s"] = benchmark::Counter(1440.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FarStokeslet);

void BM_FarStresslet(benchmark::State& state) {
  const Cloud c(1440);
  const Eigen::Vector3d x0(2.0, 0.1, 0.3), u0(0.1, 0.2, 0.3);
  for (auto _ : state)
    benchmark::DoNotOptimize(stokes::stresslet_sum(c.soa(c.x), c.soa(c.g), c.soa(c.u), 1440, x0, u0));
  state.counters["interactions/s"] = benchmark::Counter(1440.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FarStresslet);

struct Scene {
  geometry::SurfaceMesh mesh;
  stokes::BoundaryIntegralSolver solver;
  Eigen::Matrix3Xd x, load;
  stokes::LinearFlow flow;
  Scene(int ne, int nb)
      : mesh(geometry::Topology::with_elements(ne), nb), solver(mesh),
        x(geometry::place_shape(mesh, geometry::ReferenceShape::ellipsoid(1.2, 1.0, 0.8),
                                geometry::tilt_in_shear_plane(20.0))) {
    load = 0.3 * geometry::compute_first_order_geometry(mesh, x).n;
    flow.grad(0, 2) = 1.0;
  }
};

// Full solve at (N_E, N_B) = (10, 12); args: lambda x 10, threads.
void BM_Solve(benchmark::State& state) {
  static const Scene s(10, 12);
  const double lambda = static_cast<double>(state.range(0)) / 10.0;
  omp_set_num_threads(static_cast<int>(state.range(1)));
  // Warm start: the solution of a slightly different load, as in time stepping.
  const Eigen::Matrix3Xd load2 = 1.01 * s.load;
  const stokes::BieResult prev = s.solver.solve(s.x, load2, s.flow, lambda, 1.0, nullptr);
  int iterations = 0;
  for (auto _ : state) {
    const stokes::BieResult r = s.solver.solve(s.x, s.load, s.flow, lambda, 1.0, &prev.u);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.u.data());
  }
  state.counters["gmres_iterations"] = iterations;
}
BENCHMARK(BM_Solve)->Args({10, 1})->Args({10, 2})->Args({1, 1})->Args({1, 2})->Unit(benchmark::kMillisecond);

// Split of one solve at (10, 12), 2 threads: setup (geometry at all points, near lists),
// one single layer, one double-layer application.
void BM_Part(benchmark::State& state) {
  static const Scene s(10, 12);
  omp_set_num_threads(2);
  const stokes::LayerPotentials lp(s.solver.tables(), s.x);
  for (auto _ : state) {
    if (state.range(0) == 0) {
      const stokes::LayerPotentials l2(s.solver.tables(), s.x);
      benchmark::DoNotOptimize(&l2);
    } else if (state.range(0) == 1) {
      benchmark::DoNotOptimize(lp.single_layer(s.load).data());
    } else {
      benchmark::DoNotOptimize(lp.double_layer(s.load).data());
    }
  }
}
BENCHMARK(BM_Part)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Scaling with N = N_E N_B^2, lambda = 1 evaluation, 2 threads.
void BM_Scaling(benchmark::State& state) {
  const Scene s(10, static_cast<int>(state.range(0)));
  omp_set_num_threads(2);
  for (auto _ : state) benchmark::DoNotOptimize(s.solver.solve(s.x, s.load, s.flow, 1.0, 1.0, nullptr).u.data());
  state.counters["N"] = s.mesh.n_nodes();
}
BENCHMARK(BM_Scaling)->DenseRange(6, 16, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
