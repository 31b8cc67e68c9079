#include "io/accuracy_plan.hpp"


#include "core/error.hpp"
#include "io/byte_source.hpp"
#include "io/header.hpp"
#include "io/table.hpp"

namespace ngf::io {

const AccuracyPlanRun& AccuracyPlan::run(const std::string& id) const {
  for (const auto& r : runs)
    if (r.id == id) return r;
  throw core::InputError(source + ": no run row for '" + id + "'");
}

AccuracyPlan read_accuracy_plan(const std::string& path) {
  auto src = open_source(path);
  AccuracyPlan p;
  p.source = src->name();
  std::size_t n = 0;
  auto fail = [&](const std::string& what) { throw core::InputError(p.source + ":" + std::to_string(n) + ": " + what); };
  std::vector<std::pair<std::size_t, std::string>> named_runs;  // (line, run) to check once all runs are read
  for (const auto& row : read_tagged_rows(*src, accuracy_plan_key, accuracy_plan_version, "an accuracy plan")) {
    n = row.line;
    const auto& f = row.fields;
    auto need = [&](std::size_t k) {
      if (f.size() != k) fail("a '" + f[0] + "' row has " + std::to_string(f.size()) + " fields, expected " + std::to_string(k));
    };
    const std::string& kind = f[0];  // a row kind, not a key
    if (kind == "scale") {  // not key
      need(2);
      if (!p.scale.empty()) fail("a second scale row");
      p.scale = f[1];
    } else if (kind == "run") {
      need(5);
      p.runs.push_back({f[1], f[2], f[3], f[4]});
    } else if (kind == "frames") {  // not key
      need(7);
      p.frames.push_back({f[1], f[2], f[3], f[4], f[5], f[6]});
      named_runs.emplace_back(n, f[1]);
    } else if (kind == "series") {
      need(6);
      p.series.push_back({f[1], f[2], f[3], f[4], f[5]});
      named_runs.emplace_back(n, f[2]);
      named_runs.emplace_back(n, f[4]);
    } else if (kind == "exclusion") {
      need(4);
      p.exclusions.push_back({f[1], f[2], f[3]});
    } else if (kind == "layers") {
      need(6);
      p.layers.push_back({f[1], f[2], f[3], f[4], f[5]});
    } else if (kind == "pde") {
      if (f.size() < 5) fail("a 'pde' row has " + std::to_string(f.size()) + " fields, expected 4 and its outputs");
      p.pde.push_back({f[1], f[2], f[3], std::vector<std::string>(f.begin() + 4, f.end())});
    } else if (kind == "highp") {
      need(6);
      p.highp.push_back({f[1] == "-" ? std::string() : f[1], f[2], f[3], f[4], f[5]});
      if (f[1] != "-") named_runs.emplace_back(n, f[1]);
    } else {
      fail("a row of kind '" + kind + "', expected scale, run, frames, series, exclusion, layers, pde or highp");
    }
  }
  for (const auto& [line_no, id] : named_runs) {
    bool found = false;
    for (const auto& r : p.runs) found = found || r.id == id;
    if (!found) throw core::InputError(p.source + ":" + std::to_string(line_no) + ": run '" + id + "' has no run row");
  }
  if (!p.frames.empty() && p.scale.empty()) throw core::InputError(p.source + ": frames rows without the scale row");
  return p;
}

}  // namespace ngf::io
