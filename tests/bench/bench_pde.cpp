// ngf-pde-solve's solver: Newton (on ln g) against time stepping to the same residual, 100 .. 10^5
// nodes, on a chute-like profile (flowing at both walls, creeping in the middle).
//   build/tests/bench/ngf_bench_pde --benchmark_counters_tabular=true   (tests/bench/bench-pde.sh
//   runs it and prints the ratio table)
// Heap: by default glibc returns freed memory above 128 KB at the top of the heap to the system, so
// a loop of solves (~200 KB of work arrays at 1000 nodes) faults its pages in again on every solve.
// The benchmarks run with that trimming off ("kept heap", the solver's own cost, as in a process that
// solves many profiles) and, for Newton, also with the trim and mmap thresholds fixed at glibc's
// initial 128 KB ("trimmed heap"; once set, glibc no longer raises them by itself).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cmath>

#include "pde/fluidity_pde.hpp"

using namespace ngf::pde;

namespace {
Problem chute(std::size_t n) {
  constexpr double d = 8e-4;
  const Material m;
  Problem p;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / (n - 1);
    p.z.push_back(30 * d * x);
    p.mu.push_back(0.55 * std::abs(2 * x - 1));
    p.P.push_back(300 + 100 * x);
    p.d.push_back(d);
  }
  auto gl = [&](double mu, double P) {
    return std::sqrt(P / (m.rho_s * d * d)) * (m.mu_2 - m.mu_s) * (mu - m.mu_s) / (m.b * mu * (m.mu_2 - mu));
  };
  p.bottom = {Boundary::dirichlet, gl(p.mu.front(), p.P.front())};
  p.top = {Boundary::dirichlet, gl(p.mu.back(), p.P.back())};
  return p;
}

void run(benchmark::State& st, Method method, double growth, bool keep_heap) {
  // kept: no trimming, and blocks up to 32 MB from the heap rather than fresh mmap pages (setting
  // the trim threshold turns off glibc's own raising of the mmap threshold)
  mallopt(M_TRIM_THRESHOLD, keep_heap ? 1 << 30 : 128 * 1024);
  mallopt(M_MMAP_THRESHOLD, keep_heap ? 32 << 20 : 128 * 1024);
  const Problem p = chute(static_cast<std::size_t>(st.range(0)));
  const Material m;
  SolveOptions o;
  o.method = method;
  o.dt_growth = growth;
  int iterations = 0;
  for (auto _ : st) {
    const Solution s = solve(p, m, o);
    iterations = s.iterations;
    benchmark::DoNotOptimize(s.g.data());
  }
  st.counters["iterations"] = iterations;
  st.counters["nodes"] = static_cast<double>(p.z.size());
}
}  // namespace

BENCHMARK_CAPTURE(run, newton, Method::newton, 1.3, true)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, newton_trimmed_heap, Method::newton, 1.3, false)
    ->RangeMultiplier(10)
    ->Range(100, 100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, transient_adaptive_dt, Method::transient, 1.3, true)
    ->RangeMultiplier(10)
    ->Range(100, 100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, transient_fixed_dt, Method::transient, 1.0, true)
    ->RangeMultiplier(10)
    ->Range(100, 10000)
    ->Unit(benchmark::kMillisecond);
// The solve time across A on the chute-like profile at 1000 nodes (issue 29): it must not blow up as
// A -> 0, where the boundary layers shrink below the node spacing. A is the benchmark's argument in
// units of 1e-6 (1e-6 .. 50).
void across_A(benchmark::State& st) {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  const Problem p = chute(1000);
  Material m;
  m.A = static_cast<double>(st.range(0)) * 1e-6;
  int iterations = 0;
  for (auto _ : st) {
    const Solution s = solve(p, m, SolveOptions{});
    iterations = s.iterations;
    benchmark::DoNotOptimize(s.g.data());
  }
  st.counters["iterations"] = iterations;
  st.counters["A"] = m.A;
}
BENCHMARK(across_A)->Arg(1)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(440000)->Arg(5000000)->Arg(50000000)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
