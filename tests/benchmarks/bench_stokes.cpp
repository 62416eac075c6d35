// Throughput of the Stokes BIE solver (docs/performance.md). Run
// build/tests/benchmarks/bench_stokes with --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "stokes/bie_solver.hpp"
#include "stokes/symmetry.hpp"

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
  stokes::Soa3 soa(const stokes::RowMatrix& m) const {
    return {{m.row(0).data(), m.row(1).data(), m.row(2).data()}};
  }
};

// One thread: interactions (target, source) per second of the branch-free far-field kernels.
void BM_FarStokeslet(benchmark::State& state) {
  const Cloud c(1440);
  const Eigen::Vector3d x0(2.0, 0.1, 0.3);
  for (auto _ : state)
    benchmark::DoNotOptimize(stokes::stokeslet_sum(c.soa(c.x), c.soa(c.g), 1440, x0));
  state.counters["interactions/s"] = benchmark::Counter(
      1440.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FarStokeslet);

void BM_FarStresslet(benchmark::State& state) {
  const Cloud c(1440);
  const Eigen::Vector3d x0(2.0, 0.1, 0.3), u0(0.1, 0.2, 0.3);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        stokes::stresslet_sum(c.soa(c.x), c.soa(c.g), c.soa(c.u), 1440, x0, u0));
  state.counters["interactions/s"] = benchmark::Counter(
      1440.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FarStresslet);

struct Scene {
  geometry::SurfaceMesh mesh;
  Eigen::Matrix3Xd x, x_prev, load;
  stokes::LinearFlow flow;
  stokes::Symmetry symmetry;
  Scene(int ne, int nb)
      : mesh(geometry::Topology::with_elements(ne), nb),
        x(geometry::place_shape(mesh, geometry::ReferenceShape::ellipsoid(1.2, 1.0, 0.8),
                                geometry::tilt_in_shear_plane(20.0))),
        symmetry(stokes::Symmetry::none(mesh)) {
    load = 0.3 * geometry::compute_first_order_geometry(mesh, x).n;
    flow.grad(0, 2) = 1.0;
    // The geometry of the previous time step (dt = 0.02): where a run's preconditioner was
    // factored.
    x_prev = x - 0.02 * flow.at(x);
    symmetry = stokes::Symmetry::detect(mesh, x, flow.grad);
  }
  stokes::BieOptions options(bool precondition) const {
    stokes::BieOptions o;
    o.preconditioner = precondition ? stokes::Preconditioner::lu : stokes::Preconditioner::none;
    return o;
  }
};

const Scene& scene(int ne, int nb) {
  static const Scene s1012(10, 12);
  if (ne == 10 && nb == 12) return s1012;
  static const Scene s108(10, 8);
  return s108;
}

// Full solve, warm-started from the solution of a slightly different load, with the
// preconditioner factored at the previous step's geometry (as in time stepping).
// args: N_B, lambda x 10, threads, symmetry (0/1), preconditioner (0 none, 1 lu).
void BM_Solve(benchmark::State& state) {
  const Scene& s = scene(10, static_cast<int>(state.range(0)));
  const double lambda = static_cast<double>(state.range(1)) / 10.0;
  omp_set_num_threads(static_cast<int>(state.range(2)));
  stokes::BoundaryIntegralSolver solver(s.mesh, s.options(state.range(4) != 0),
                                        state.range(3) != 0 ? &s.symmetry : nullptr);
  const Eigen::Matrix3Xd load2 = 1.01 * s.load;
  solver.solve(s.x_prev, load2, s.flow, lambda, 1.0, nullptr);  // factors there
  const stokes::BieResult prev = solver.solve(s.x_prev, load2, s.flow, lambda, 1.0, nullptr);
  int iterations = 0;
  const long factorisations = solver.counters().factorisations;
  for (auto _ : state) {
    const stokes::BieResult r = solver.solve(s.x, s.load, s.flow, lambda, 1.0, &prev.u);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.u.data());
  }
  state.counters["gmres_iterations"] = iterations;
  state.counters["refactorisations"] =
      static_cast<double>(solver.counters().factorisations - factorisations);
  state.counters["targets"] = s.symmetry.n_representatives() * (state.range(3) != 0) +
                              s.mesh.n_nodes() * (state.range(3) == 0);
}
BENCHMARK(BM_Solve)
    ->ArgNames({"NB", "lambda10", "threads", "sym", "lu"})
    ->Args({12, 1, 2, 0, 0})
    ->Args({12, 1, 2, 0, 1})
    ->Args({12, 1, 2, 1, 0})
    ->Args({12, 1, 2, 1, 1})
    ->Args({12, 10, 2, 0, 0})
    ->Args({12, 10, 2, 1, 0})
    ->Args({12, 1, 1, 1, 1})
    ->Args({12, 10, 1, 1, 0})
    ->Args({8, 1, 2, 0, 0})
    ->Args({8, 1, 2, 1, 1})
    ->Args({8, 10, 2, 1, 0})
    ->Unit(benchmark::kMillisecond);

// The area constraint's pair of solves (the load with the flow, and a response load without),
// warm as BM_Solve, fused or one after the other (BieOptions::response); args: N_B, lambda x 10,
// threads, fused (0/1). Symmetric solve, LU preconditioner.
void BM_SolvePair(benchmark::State& state) {
  const Scene& s = scene(10, static_cast<int>(state.range(0)));
  const double lambda = static_cast<double>(state.range(1)) / 10.0;
  omp_set_num_threads(static_cast<int>(state.range(2)));
  stokes::BieOptions o = s.options(true);
  o.response =
      state.range(3) != 0 ? stokes::ResponseSolve::fused : stokes::ResponseSolve::sequential;
  stokes::BoundaryIntegralSolver solver(s.mesh, o, &s.symmetry);
  const Eigen::Matrix3Xd dload = 2.0 * s.load, load2 = 1.01 * s.load, dload2 = 1.01 * dload;
  solver.solve_with_response(s.x_prev, load2, dload2, s.flow, lambda, 1.0, nullptr, nullptr);
  const stokes::BiePair prev =
      solver.solve_with_response(s.x_prev, load2, dload2, s.flow, lambda, 1.0, nullptr, nullptr);
  int iterations = 0;
  const long factorisations = solver.counters().factorisations;
  for (auto _ : state) {
    const stokes::BiePair r =
        solver.solve_with_response(s.x, s.load, dload, s.flow, lambda, 1.0, &prev.u.u, &prev.du.u);
    iterations = r.u.iterations + r.du.iterations;
    benchmark::DoNotOptimize(r.u.u.data());
    benchmark::DoNotOptimize(r.du.u.data());
  }
  state.counters["gmres_iterations"] = iterations;
  state.counters["refactorisations"] =
      static_cast<double>(solver.counters().factorisations - factorisations);
}
BENCHMARK(BM_SolvePair)
    ->ArgNames({"NB", "lambda10", "threads", "fused"})
    ->ArgsProduct({{12}, {1}, {2}, {0, 1}})
    ->Args({8, 1, 2, 0})
    ->Args({8, 1, 2, 1})
    ->Unit(benchmark::kMillisecond);

// Parts of one solve at (10, N_B); args: part, symmetry, N_B, threads. Parts: 0 setup (geometry
// at all points, near lists, stored Duffy geometry), 1 one single layer, 2 one double-layer
// application, 3 the dense assembly of the double layer, 4 the LU factorisation of it.
void BM_Part(benchmark::State& state) {
  const Scene& s = scene(10, static_cast<int>(state.range(2)));
  omp_set_num_threads(static_cast<int>(state.range(3)));
  const stokes::QuadratureTables tables(s.mesh, stokes::BieOptions{});
  const stokes::Symmetry* sym = state.range(1) != 0 ? &s.symmetry : nullptr;
  stokes::LayerPotentials lp(tables, sym);
  lp.reset(s.x, true);
  Eigen::Matrix3Xd out(3, lp.n_targets());
  Eigen::MatrixXd D(3 * lp.n_targets(), 3 * lp.n_targets());
  if (state.range(0) == 4) lp.assemble_double_layer(D);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(D.rows());
  for (auto _ : state) {
    switch (state.range(0)) {
      case 0:
        lp.reset(s.x, true);
        break;
      case 1:
        lp.single_layer(s.load, out);
        break;
      case 2:
        lp.double_layer(s.load, out);
        break;
      case 3:
        lp.assemble_double_layer(D);
        break;
      default:
        lu.compute(D);
        break;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(D.data());
  }
}
BENCHMARK(BM_Part)
    ->ArgNames({"part", "sym", "NB", "threads"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}, {12}, {2}})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1}, {8}, {1}})
    ->Unit(benchmark::kMillisecond);

// Scaling with N = N_E N_B^2, lambda = 1 evaluation, 2 threads.
void BM_Scaling(benchmark::State& state) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10),
                                   static_cast<int>(state.range(0)));
  const Eigen::Matrix3Xd x =
      geometry::place_shape(mesh, geometry::ReferenceShape::ellipsoid(1.2, 1.0, 0.8),
                            geometry::tilt_in_shear_plane(20.0));
  const Eigen::Matrix3Xd load = 0.3 * geometry::compute_first_order_geometry(mesh, x).n;
  stokes::LinearFlow flow;
  flow.grad(0, 2) = 1.0;
  stokes::BoundaryIntegralSolver solver(mesh);
  omp_set_num_threads(2);
  for (auto _ : state)
    benchmark::DoNotOptimize(solver.solve(x, load, flow, 1.0, 1.0, nullptr).u.data());
  state.counters["N"] = mesh.n_nodes();
}
BENCHMARK(BM_Scaling)->DenseRange(6, 16, 2)->Unit(benchmark::kMillisecond);

// The λ = 1 evaluation (one single layer with its setup) at (10, N_B) with each singular rule,
// 2 threads, no symmetry. args: N_B, rule (0 the default sized rule, 1 the fixed 10 x 6 of
// before, 2 the fixed 20 x 12). Counter duffy_points: mean Duffy points per centre node.
void BM_SingularRule(benchmark::State& state) {
  const geometry::SurfaceMesh mesh(geometry::Topology::with_elements(10),
                                   static_cast<int>(state.range(0)));
  const Eigen::Matrix3Xd x =
      geometry::place_shape(mesh, geometry::ReferenceShape::ellipsoid(1.2, 1.0, 0.8),
                            geometry::tilt_in_shear_plane(20.0));
  const Eigen::Matrix3Xd load = 0.3 * geometry::compute_first_order_geometry(mesh, x).n;
  stokes::LinearFlow flow;
  flow.grad(0, 2) = 1.0;
  stokes::BieOptions o;
  if (state.range(1) != 0) {
    o.singular_radial = state.range(1) == 1 ? 10 : 20;
    o.singular_angular = state.range(1) == 1 ? 6 : 12;
  }
  stokes::BoundaryIntegralSolver solver(mesh, o);
  omp_set_num_threads(2);
  for (auto _ : state)
    benchmark::DoNotOptimize(solver.solve(x, load, flow, 1.0, 1.0, nullptr).u.data());
  const stokes::QuadratureTables tables(mesh, o);
  state.counters["duffy_points"] =
      static_cast<double>(tables.duffy_rows()) / mesh.nodes_per_element();
}
BENCHMARK(BM_SingularRule)
    ->ArgNames({"NB", "rule"})
    ->ArgsProduct({{8, 10, 12}, {0, 1}})
    ->Args({10, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
