#include "tools/bin_command.hpp"
#include "io/file_identity.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "analysis/frame_loop.hpp"
#include "binning/layers.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "io/layer_writer.hpp"
#include "io/header.hpp"

namespace ngf::tools {

using namespace ngf::binning;  // the tool of this part of the library

namespace {

std::string join(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + std::to_string(v[i]);
  return s;
}

class BinAnalysis final : public analysis::FrameAnalysis<LayerFrame> {
 public:
  BinAnalysis(const BinOptions& opt, const core::Provenance& prov, BinSettings base,
              std::optional<io::Header> meta)
      : opt_(opt), prov_(prov), base_(std::move(base)), meta_(std::move(meta)) {}

  void begin(const dump::Frame& first) override {
    BinSettings s = base_;
    s.classes = resolve_wall_types(s.classes, first);
    double d = opt_.d;
    if (d <= 0 && meta_ && meta_->has("d_m")) d = meta_->number("d_m");
    if (d <= 0) {  // mean diameter of the first frame's grains (walls are of the same material)
      double sum = 0;
      for (double di : first.diameter) sum += di;
      d = first.size() ? sum / first.size() : 0;
    }
    if (!(d > 0)) throw core::InputError(first.header.where() + ": cannot determine the mean diameter d");
    s.layer_width = opt_.layer_width_d * d;
    s.n_layers = 1;
    const double zb = LayerBinner(s).wall_heights(first).bottom;
    const double z0 = s.origin == Origin::bottom_wall ? zb : first.header.box.lo[2];
    s.n_layers = opt_.n_layers > 0 ? opt_.n_layers
                                   : static_cast<int>(std::ceil((first.header.box.hi[2] - z0) / s.layer_width));
    if (s.n_layers <= 0) throw core::InputError(first.header.where() + ": the bottom wall is at or above the box top");
    if (s.n_layers > 1'000'000) throw core::UsageError("more than 10^6 layers: check the layer width");
    binner_.emplace(s);
    n_layers_ = s.n_layers;

    io::LayerFileHeader h;
    h.provenance = prov_;
    h.layer_width = s.layer_width;
    h.n_layers = s.n_layers;
    auto& a = h.attributes;
    a.set("layer_width_m", core::shortest(s.layer_width));
    a.set("layer_width_d", core::shortest(opt_.layer_width_d));
    a.set("n_layers", std::to_string(s.n_layers));
    a.set("weighting", to_string(s.weighting));
    a.set("grid_origin", s.origin == Origin::box_bottom ? "box bottom"
                                  : s.flat_walls         ? "bottom wall plane"
                                                         : "bottom wall surface, mean(z+R)");
    a.set("wall_faces", s.flat_walls ? "the wall planes"
                                              : "mean z+R of the bottom wall's grains within one diameter of its highest, "
                                                "mean z-R of the top wall's within one of its lowest");
    if (s.flat_walls) {
      a.set("flat_walls_m", core::shortest(s.flat_walls->at(0)) + " " + core::shortest(s.flat_walls->at(1)));
    } else {
      a.set("bottom_wall_types", s.classes.bottom_wall_types.empty() ? "none" : join(s.classes.bottom_wall_types));
      a.set("top_wall_types", s.classes.top_wall_types.empty() ? "none" : join(s.classes.top_wall_types));
    }
    a.set("d_m", core::shortest(d));
    a.set("rho_s_kg_per_m3", core::shortest(s.rho_s));
    a.set("box_x_m", core::shortest(first.header.box.length(0)));
    a.set("box_y_m", core::shortest(first.header.box.length(1)));
    a.set("box_z_lo_m", core::shortest(first.header.box.lo[2]));
    a.set("box_z_hi_m", core::shortest(first.header.box.hi[2]));
    a.set("flow_types", s.classes.flow_types.empty() ? "all non-wall" : join(s.classes.flow_types));
    a.set("stress_kinetic", "from velocity fluctuations about the interpolated layer mean");
    a.set("stress_contact", s.stress ? "per-atom virial (LAMMPS stress/atom), xy xz yz = dx*fy dx*fz dy*fz"
                                              : "not computed (no stress asked for)");
    a.set("stress_sign", "Cauchy (compression negative)");
    // the layers' frame: x, y, z are the dump's axes in this order (z the layers' normal); vectors in
    // the flow metadata are given in the layers' frame from here on, the dump's kept beside
    static const char* const axis_name[3] = {"x", "y", "z"};
    const auto p = dump::axis_permutation(opt_.normal_axis);
    a.set("gradient_axis", axis_name[opt_.normal_axis]);
    a.set("layer_frame_axes", std::string("x y z = the dump's ") + axis_name[p[0]] + " " + axis_name[p[1]] + " " +
                                           axis_name[p[2]]);
    if (meta_ && meta_->has("gravity_m_per_s2") && opt_.normal_axis != 2) {
      const auto g = io::parse_vector3(meta_->text("gravity_m_per_s2"), opt_.meta + ": gravity_m_per_s2");
      const auto gl = dump::to_layer_frame(g, opt_.normal_axis);
      a.set("gravity_m_per_s2", core::shortest(gl[0]) + " " + core::shortest(gl[1]) + " " + core::shortest(gl[2]));
      a.set("gravity_dump_frame_m_per_s2", meta_->text("gravity_m_per_s2"));
    }
    if (meta_)  // the flow's metadata, carried forward for later tools (keys set above win)
      for (const auto& entry : meta_->entries())
        if (!a.has(entry.first)) a.set(entry.first, entry.second);
    writer_ = io::open_layer_writer(opt_.output, h, io::WriterOptions{opt_.threads > 1});
  }

  LayerFrame analyse(const dump::Frame& f) const override { return binner_->bin(f); }
  void collect(LayerFrame&& r) override { writer_->write(r); }
  void finish() override { writer_->close(); }
  int n_layers() const { return n_layers_; }

 private:
  const BinOptions& opt_;
  const core::Provenance& prov_;
  BinSettings base_;
  std::optional<io::Header> meta_;
  std::optional<LayerBinner> binner_;
  std::unique_ptr<io::LayerWriter> writer_;
  int n_layers_ = 0;
};

}  // namespace

BinSummary run_bin(const BinOptions& opt, const core::Provenance& prov,
                   std::function<void(const core::Progress&)> progress) {
  if (opt.inputs.empty()) throw core::UsageError("no input dump files given");
  // the dumps a pattern names, once: checked against the outputs, then read
  const std::vector<std::string> dumps = dump::expand_inputs(opt.inputs);
  {
    io::RunFiles files{dumps, {opt.output}, {}};
    if (!opt.meta.empty()) files.inputs.push_back(opt.meta);
    io::refuse_outputs_onto_inputs(files);
  }
  if (!(opt.layer_width_d > 0)) throw core::UsageError("the layer width must be positive");
  std::optional<io::Header> meta;
  if (!opt.meta.empty()) meta = io::read_metadata(opt.meta);

  BinSettings s;
  s.weighting = opt.weighting;
  s.origin = opt.origin;
  s.rho_s = opt.rho_s > 0 ? opt.rho_s : (meta && meta->has("rho_s_kg_per_m3") ? meta->number("rho_s_kg_per_m3") : 2500);
  s.dt = opt.dt > 0 ? opt.dt : (meta && meta->has("dt_s") ? meta->number("dt_s") : 0);
  s.stress = !opt.no_stress;
  s.classes.flow_types = opt.flow_types;
  s.classes.wall_types = opt.wall_types;
  s.classes.bottom_wall_types = opt.bottom_wall_types;
  s.classes.top_wall_types = opt.top_wall_types;
  const bool walls_given = !opt.wall_types.empty() || !opt.bottom_wall_types.empty() || !opt.top_wall_types.empty();
  if (!opt.flat_walls.empty()) {
    if (opt.flat_walls.size() != 2) throw core::UsageError("flat walls need two heights, Z_LO,Z_HI");
    if (walls_given) throw core::UsageError("flat walls and wall grain types exclude each other");
    s.flat_walls = std::array<double, 2>{opt.flat_walls[0], opt.flat_walls[1]};
  }
  if (meta) {
    if (s.classes.flow_types.empty() && meta->has("flow_types")) s.classes.flow_types = meta->integers("flow_types");
    if (!walls_given && !s.flat_walls) {
      if (meta->has("bottom_wall_types")) s.classes.bottom_wall_types = meta->integers("bottom_wall_types");
      if (meta->has("top_wall_types")) s.classes.top_wall_types = meta->integers("top_wall_types");
    }
  }
  dump::ReaderOptions ro;
  ro.stress_prefix = opt.stress_prefix;
  ro.require_stress = !opt.no_stress;
  ro.binary_columns = opt.binary_columns;
  ro.normal_axis = opt.normal_axis;
  dump::DumpSeries series(dumps, ro);
  BinAnalysis an(opt, prov, s, std::move(meta));
  analysis::LoopOptions lo;
  lo.threads = opt.threads;
  lo.progress = std::move(progress);
  analysis::run_frame_loop(series, an, lo);
  return BinSummary{series.frames_read(), series.frames_skipped(), an.n_layers()};
}

}  // namespace ngf::tools
