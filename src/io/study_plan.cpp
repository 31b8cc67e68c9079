#include "io/study_plan.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <cmath>

#include "core/error.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"
#include "io/header.hpp"
#include "io/table.hpp"

namespace ngf::io {

namespace {
std::string optional_dir(const std::string& s) { return s == "-" ? std::string() : s; }

// K.EXT files of dir, in order of K
std::vector<std::string> numbered(const std::string& dir, const std::string& ext) {
  namespace fs = std::filesystem;
  std::vector<std::pair<double, std::string>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= ext.size() || name.compare(name.size() - ext.size(), ext.size(), ext) != 0) continue;
    const std::string stem = name.substr(0, name.size() - ext.size());
    if (stem.empty() || !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    double k = 0;
    if (core::scan_number(stem.data(), stem.data() + stem.size(), k) != stem.data() + stem.size()) continue;
    found.emplace_back(k, e.path().string());
  }
  if (ec) throw core::InputError(dir + ": cannot read the jackknife directory (" + ec.message() + ")");
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& [k, p] : found) out.push_back(std::move(p));
  return out;
}
}  // namespace

std::vector<std::string> jackknife_profiles(const std::string& dir) { return numbered(dir, ".profile.tsv"); }
std::vector<std::string> jackknife_headlines(const std::string& dir) {
  if (!std::filesystem::exists(std::filesystem::path(dir) / ".headlines")) return {};
  return numbered(dir + "/headlines", ".headline.tsv");
}

StudyPlan read_study_plan(const std::string& path) {
  auto src = open_source(path);
  StudyPlan p;
  p.source = src->name();
  std::size_t n = 0;
  auto fail = [&](const std::string& what) { throw core::InputError(p.source + ":" + std::to_string(n) + ": " + what); };
  for (const auto& row : read_tagged_rows(*src, study_plan_key, study_plan_version, "a study plan")) {
    n = row.line;
    const auto& f = row.fields;
    auto need = [&](std::size_t k) {
      if (f.size() != k) fail("a '" + f[0] + "' row has " + std::to_string(f.size()) + " fields, expected " + std::to_string(k));
    };
    if (f[0] == "flow") {  // (a row kind, not key)
      need(8);
      if (f[1] != "flow" && f[1] != "planar") fail("table '" + f[1] + "', expected flow or planar");  // not key
      p.order.push_back({PlanEntry::flow, p.flows.size()});
      p.flows.push_back({f[1], f[2], f[3], f[4], f[5], f[6], optional_dir(f[7])});
    } else if (f[0] == "note") {
      need(4);
      if (f[1] != "flow" && f[1] != "planar") fail("table '" + f[1] + "', expected flow or planar");  // not key
      p.order.push_back({PlanEntry::note, p.notes.size()});
      p.notes.push_back({f[1], f[2], f[3]});
    } else if (f[0] == "compare") {
      need(5);
      PlanComparison c{f[1], f[2], f[4], 0, {}};
      double parts = 0;
      const char* e = f[3].data() + f[3].size();
      if (f[3].empty() || core::scan_number(f[3].data(), e, parts) != e || parts < 1 || parts != std::floor(parts))
        fail("parts '" + f[3] + "' is not a count");
      c.parts = static_cast<std::size_t>(parts);
      p.order.push_back({PlanEntry::comparison, p.comparisons.size()});
      p.comparisons.push_back(std::move(c));
    } else if (f[0] == "side") {
      need(7);
      if (p.comparisons.empty() || p.comparisons.back().id != f[1]) fail("a side of '" + f[1] + "' not after its compare row");
      if (f[3] != "base" && f[3] != "run") fail("role '" + f[3] + "', expected base or run");
      p.comparisons.back().sides.push_back({f[2], f[3], f[4], f[5], optional_dir(f[6])});
    } else if (f[0] == "core") {
      need(6);
      p.order.push_back({PlanEntry::core, p.cores.size()});
      p.cores.push_back({f[1], f[2], optional_dir(f[3]), f[4], optional_dir(f[5])});
    } else if (f[0] == "status_flow") {
      need(5);
      if (f[1] != "long" && f[1] != "small") fail("scale '" + f[1] + "', expected long or small");
      p.status_flows.push_back({f[1], f[2], optional_dir(f[3]), optional_dir(f[4])});
      if (f[1] == "long" && (p.status_flows.back().small_profile.empty() || p.status_flows.back().ledger.empty()))
        fail("a long flow needs its small-scale profile and its ledger");
    } else if (f[0] == "status_fit") {
      need(4);
      if (!p.status_parameters.empty()) fail("a second status_fit row");
      p.status_parameters = f[1], p.status_collapse = f[2], p.status_report = f[3];
    } else if (f[0] == "status_half") {
      need(3);
      p.status_halves.push_back({f[1], f[2]});
    } else {
      fail("a row of kind '" + f[0] + "', expected flow, note, compare, side, core, status_flow, status_fit or status_half");
    }
  }
  for (const auto& c : p.comparisons) {
    const bool paired = c.sides.size() >= 2 && c.sides.size() % 2 == 0;
    bool ok = paired;
    for (std::size_t k = 0; ok && k < c.sides.size(); k += 2)
      ok = c.sides[k].role == "base" && c.sides[k + 1].role == "run" && c.sides[k].variant == c.sides[k + 1].variant;
    if (!ok || c.sides[0].variant != "baseline")
      throw core::InputError(p.source + ": comparison '" + c.id + "' needs its baseline's base and run first, then each variant's base and run");
  }
  return p;
}

}  // namespace ngf::io
