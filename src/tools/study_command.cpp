#include "tools/study_command.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/file_identity.hpp"

namespace ngf::tools {

namespace {
std::vector<io::ProfileFile> read_profiles(const std::vector<std::string>& paths) {
  std::vector<io::ProfileFile> v;
  for (const auto& p : paths) v.push_back(io::read_profile(p));
  return v;
}
std::vector<io::ProfileFile> replicates_of(const std::string& jk_dir) {
  return jk_dir.empty() ? std::vector<io::ProfileFile>{} : read_profiles(io::jackknife_profiles(jk_dir));
}
std::string in_dir(const std::string& dir, const std::string& file) { return (std::filesystem::path(dir) / file).string(); }

study::Side read_side(const io::PlanSide& s, const std::string& flow) {
  study::Side side{io::read_profile(in_dir(s.analysis_dir, "profiles/" + flow + ".profile.tsv")), std::nullopt, std::nullopt,
                   io::read_headline(s.headline), {}, {}};
  if (side.profile.family() == io::family_planar)
    side.fit = io::read_parameters(in_dir(s.analysis_dir, "parameters.tsv"));
  else
    side.summary = io::read_comparison_summary(in_dir(s.analysis_dir, "summary.tsv"));
  if (!s.jackknife_dir.empty()) {
    side.replicates = replicates_of(s.jackknife_dir);
    for (const auto& h : io::jackknife_headlines(s.jackknife_dir)) side.replicate_headlines.push_back(io::read_headline(h));
  }
  return side;
}
}  // namespace

CellStudyTables cell_study_tables(const io::StudyPlan& plan) {
  CellStudyTables t;
  t.order = plan.order;
  for (const auto& r : plan.flows) {
    CellStudyTables::FlowRow f{r, std::nullopt, std::nullopt, std::nullopt, 0};
    const io::ProfileFile p = io::read_profile(r.profile);
    f.window_d_over_V0 = p.window_d_over_V0();
    if (r.table == "planar") {
      f.bulk = study::bulk_point(p, io::read_parameters(in_dir(r.analysis_dir, "parameters.tsv")));
    } else {
      const io::ComparisonSummary s = io::read_comparison_summary(in_dir(r.analysis_dir, "summary.tsv"));
      const io::SummaryFlow* sf = s.find(r.flow);
      if (!sf) throw core::InputError(s.source + ": no flow " + r.flow);
      f.summary = *sf;
      f.dense = study::dense_end(p, replicates_of(r.jackknife_dir));
    }
    t.flows.push_back(std::move(f));
  }
  for (const auto& n : plan.notes) t.notes.push_back({n});
  for (const auto& c : plan.comparisons) {
    std::map<std::string, stats::SideValue> base, run;
    std::vector<std::pair<std::map<std::string, stats::SideValue>, std::map<std::string, stats::SideValue>>> variants;
    bool planar = false;
    for (std::size_t k = 0; k < c.sides.size(); k += 2) {
      const study::Side b = read_side(c.sides[k], c.flow), r = read_side(c.sides[k + 1], c.flow);
      planar = b.profile.family() == io::family_planar;
      if (k == 0) {
        base = study::side_numbers(b, c.flow);
        run = study::side_numbers(r, c.flow);
      } else {
        variants.emplace_back(study::side_numbers(b, c.flow), study::side_numbers(r, c.flow));
      }
    }
    t.comparisons.push_back(study::compare_runs(c.id, c.factor, c.flow, c.parts, planar, base, run, variants));
  }
  for (const auto& c : plan.cores)
    t.cores.push_back(study::compare_cores(c.label, io::read_profile(c.base_profile), replicates_of(c.base_jackknife),
                                           io::read_profile(c.run_profile), replicates_of(c.run_jackknife)));
  return t;
}

void run_study_cell(const StudyOptions& opt, const core::Provenance& prov) {
  const char* names[] = {"flow.md", "planar.md", "core.md", "verdicts.md", "summary.md"};
  std::vector<std::string> outputs;
  for (const char* n : names) outputs.push_back(in_dir(opt.out_dir, n));
  io::refuse_outputs_onto_inputs({{opt.plan}, outputs, {}});
  const io::StudyPlan plan = io::read_study_plan(opt.plan);
  const CellStudyMarkdown md = render_cell_study(cell_study_tables(plan), prov);
  std::filesystem::create_directories(opt.out_dir);
  io::OutputSet set;  // the five tables together or none
  const std::string* texts[] = {&md.flow, &md.planar, &md.core, &md.verdicts, &md.summary};
  for (std::size_t k = 0; k < outputs.size(); ++k) io::write_text_output(outputs[k], *texts[k]);
  set.commit();
}

}  // namespace ngf::tools
