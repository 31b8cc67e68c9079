// Dump-reading throughput against a bare parse loop (std::from_chars and strtod over the same bytes).
// Run: make bench. The MB/s of ngf-bin itself, against cat and zstd -dc, is in tests/bench/bench-ngf-bin.sh.
#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdlib>
#include <fast_float/fast_float.h>
#include <string>
#include <vector>

#include "dump/reader.hpp"

namespace {
std::string make_rows(int n) {
  std::string s;
  for (int i = 0; i < n; ++i)
    s += std::to_string(i + 1) +
         " 1 0.000812345 6.98765e-07 0.00123456 0.00234567 0.00345678 0.0123456 -0.00123456 0.000345678 "
         "-1.23456e-08 -2.34567e-08 -3.45678e-08 1.23456e-09 -2.34567e-09 3.45678e-10\n";
  return s;
}
const std::string rows = make_rows(100000);

void BM_BareFastFloat(benchmark::State& st) {
  for (auto _ : st) {
    double sum = 0;
    const char* p = rows.data();
    const char* e = p + rows.size();
    while (p < e) {
      while (p < e && (*p == ' ' || *p == '\n')) ++p;
      if (p == e) break;
      double x;
      auto r = fast_float::from_chars(p, e, x);
      sum += x;
      p = r.ptr;
    }
    benchmark::DoNotOptimize(sum);
  }
  st.SetBytesProcessed(st.iterations() * rows.size());
}
BENCHMARK(BM_BareFastFloat);

void BM_BareStrtod(benchmark::State& st) {
  for (auto _ : st) {
    double sum = 0;
    const char* p = rows.data();
    char* q;
    for (;;) {
      double x = std::strtod(p, &q);
      if (q == p) break;
      sum += x;
      p = q;
    }
    benchmark::DoNotOptimize(sum);
  }
  st.SetBytesProcessed(st.iterations() * rows.size());
}
BENCHMARK(BM_BareStrtod);

void BM_ParseFrame(benchmark::State& st) {
  ngf::dump::RawFrame raw;
  raw.header.natoms = 100000;
  raw.header.columns = {"id", "type", "diameter", "mass", "x", "y", "z", "vx", "vy", "vz",
                        "c_s[1]", "c_s[2]", "c_s[3]", "c_s[4]", "c_s[5]", "c_s[6]"};
  raw.header.source = "bench";
  raw.body.assign(rows.begin(), rows.end());
  ngf::dump::ReaderOptions opt;
  ngf::dump::Frame f;
  for (auto _ : st) {
    ngf::dump::parse_frame(raw, opt, f);
    benchmark::DoNotOptimize(f.z.data());
  }
  st.SetBytesProcessed(st.iterations() * rows.size());
  st.counters["particles/s"] = benchmark::Counter(st.iterations() * 100000.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseFrame);
}  // namespace

BENCHMARK_MAIN();
