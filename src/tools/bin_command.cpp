#include "tools/bin_command.hpp"
#include "io/metadata_keys.hpp"
#include "io/file_identity.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "analysis/frame_loop.hpp"
#include "binning/geometry.hpp"
#include "binning/cylinder_cells.hpp"
#include "binning/layers.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/given.hpp"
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

// rho_s, d and dt as given (an option or the metadata) are checked against what the dump's own columns say
// of them (binning::frame_carries, core::check_given); either way the source goes into the output's metadata.
using core::Given;
inline constexpr double density_tolerance = 0.02, diameter_tolerance = 0.05, time_step_tolerance = 1e-4;
// a solid's density in kg/m^3 lies well inside this; a mass over volume outside it says the numbers are not SI
inline constexpr double plausible_density_lo = 100, plausible_density_hi = 30000;
bool agree(double a, double b, double tol) { return std::abs(a / b - 1) <= tol; }
std::string num(double x) { return core::format("%.6g", x); }

class BinAnalysis final : public analysis::FrameAnalysis<LayerFrame> {
 public:
  BinAnalysis(const BinOptions& opt, const core::Provenance& prov, BinSettings base,
              std::optional<io::Header> meta)
      : opt_(opt), prov_(prov), base_(std::move(base)), meta_(std::move(meta)) {}

  // The unit system: as asked, else the dump's ITEM: UNITS, else the metadata's (SI when it says none:
  // our decks' metadata are SI); a dump or metadata that says otherwise than asked is refused.
  core::Units resolve_units(const dump::Frame& f) const {
    std::optional<core::Units> dump_units;
    if (!f.header.units.empty()) {
      dump_units = core::parse_units(f.header.units);
      if (!dump_units)
        throw core::InputError(f.header.where() + ": the dump's units are '" + f.header.units +
                               "': only si and lj are supported (the labels of every output depend on them)");
    }
    const core::Units meta_units = meta_ && meta_->has(io::key::units) ? core::parse_units(meta_->text(io::key::units)).value_or(core::Units::si)
                                                               : core::Units::si;
    if (opt_.units && dump_units && *opt_.units != *dump_units)
      throw core::UsageError(f.header.where() + ": the dump says its units are " + f.header.units + ", not the " +
                             core::units_name(*opt_.units) + " asked for");
    const core::Units u = opt_.units ? *opt_.units : dump_units ? *dump_units : meta_units;
    if (meta_ && u != meta_units)
      throw core::UsageError(opt_.meta + ": the metadata are in " + core::units_name(meta_units) + " units, the run in " +
                             core::units_name(u));
    return u;
  }
  // rho_s from the grains' own mass and diameter (per volume, in 2-D per area): in lj units and in 2-D
  // there is no default to fall back on, so a dump without masses cannot give it
  double density_of_grains(const dump::Frame& f, int dimension, const char* why) const {
    if (f.mass.empty())
      throw core::InputError(f.header.where() + ": " + why + ": the solid density has no default; the dump has no mass "
                             "column to take it from, so it must be given",
                             core::Remedy::give_solid_density);
    double sum = 0;
    for (std::size_t i = 0; i < f.size(); ++i) sum += f.mass[i] / grain_measure(f.diameter[i], dimension);
    return sum / static_cast<double>(f.size());
  }

  binning::CylinderAxis axis() const { return {(*opt_.cylinder_axis)[0], (*opt_.cylinder_axis)[1]}; }
  // the largest circle about the axis in the box; a usage error when the axis lies outside it
  double check_axis_in_box(const dump::Frame& first) const {
    const auto& box = first.header.box;
    const binning::CylinderAxis a = axis();
    const double inscribed = std::min({a.x0 - box.lo[0], box.hi[0] - a.x0, a.y0 - box.lo[1], box.hi[1] - a.y0});
    if (!(inscribed > 0))
      throw core::UsageError(first.header.where() + ": the cylinder's axis (" + num(a.x0) + ", " + num(a.y0) + ") lies outside the box");
    return inscribed;
  }

  // cylindrical shells (binning/cylinder_cells.hpp) from the inner cylinder's face (the axis without one) to
  // the outer's (the largest circle in the box without one), each layer_width wide
  void begin_shells(const dump::Frame& first, const BinSettings& s, double d, core::Units units) {
    binning::CylinderSettings cs;
    cs.grid.axis = axis();
    cs.dimension = s.plane.dimension;
    cs.rho_s = s.rho_s, cs.dt = s.dt, cs.classes = s.classes, cs.stress = s.stress;
    cs.grid.dr = s.layer_width, cs.grid.n_r = 1;
    const auto wr = binning::CylinderBinner(cs).wall_radii(first);
    const double inscribed = check_axis_in_box(first);
    cs.grid.r_min = cs.classes.bottom_wall_types.empty() ? 0.0 : wr.inner_face;
    const double r_max = cs.classes.top_wall_types.empty() ? inscribed : wr.outer_face;
    cs.grid.n_r = opt_.n_layers > 0 ? opt_.n_layers : static_cast<int>(std::ceil((r_max - cs.grid.r_min) / cs.grid.dr));
    if (cs.grid.n_r <= 0)
      throw core::InputError(first.header.where() + ": the inner cylinder's face (r = " + num(cs.grid.r_min) + ") is at or beyond " +
                             num(r_max) + ", the outer edge");
    if (cs.grid.n_r > 1'000'000) throw core::UsageError("more than 10^6 shells: check the shell width");
    if (const auto bad = binning::theta_imbalance(first, cs.grid, cs.classes))
      throw core::InputError(first.header.where() + ": not axisymmetric about the axis (" + num(cs.grid.axis.x0) + ", " + num(cs.grid.axis.y0) +
                             "): the shell at r = " + num(bad->r / d) + " d holds " + std::to_string(bad->fewest) + " of its " +
                             std::to_string(bad->grains) + " grains in its emptiest eighth of theta, against " + core::format("%.1f", bad->mean) +
                             " in the mean eighth (a heap, or the axis off the centre): cylindrical shells would average over theta");
    bin_ = [b = binning::CylinderBinner(cs)](const dump::Frame& f) { return b.bin(f); };
    n_layers_ = cs.grid.n_r;
    io::LayerFileHeader h;
    h.layer_width = cs.grid.dr;
    h.n_layers = cs.grid.n_r;
    h.geometry = io::LayerGeometry::cylindrical;
    auto& a = h.attributes;
    a.set(io::key::geometry, io::geometry_cylindrical);
    a.set(io::key::axis_x_m, num(cs.grid.axis.x0));
    a.set(io::key::axis_y_m, num(cs.grid.axis.y0));
    a.set(io::key::grid_r_min_m, core::shortest(cs.grid.r_min));
    a.set(io::key::weighting, cs.dimension == 2 ? "exact area of the disk in the shell" : "exact volume of the sphere in the shell");
    a.set(io::key::grid_origin, cs.classes.bottom_wall_types.empty() ? "the axis" : "the inner cylinder's face in the first frame (fixed)");
    a.set("wall_faces", "wall_bottom_*: the inner cylinder's radii (mean r+R of its grains, and of those within one diameter of the "
                        "outermost), wall_top_*: the outer's (mean r-R)");
    a.set(io::key::bottom_wall_types, cs.classes.bottom_wall_types.empty() ? "none" : join(cs.classes.bottom_wall_types));
    a.set(io::key::top_wall_types, cs.classes.top_wall_types.empty() ? "none" : join(cs.classes.top_wall_types));
    a.set("cylinder_walls", "bottom_wall_types: the inner cylinder's grains, top_wall_types: the outer's");
    a.set("velocity", "polar: velocity_r, angular_velocity = sum w v_theta / sum w r (exact for a rigid rotation), velocity_z");
    a.set("stress_kinetic", "from velocity fluctuations about the local mean flow: v_r and v_z interpolated in r, omega(r) r in theta");
    open_output(h, s, d, units, first);
  }

  // a frame with no grains to bin: no atoms yet (a pour's first frames), or only wall grains
  bool nothing_to_analyse(const dump::Frame& f) const override { return !has_flowing_grains(base_.classes, f); }

  void begin(const dump::Frame& first, const analysis::LeadingFrames& leading) override {
    leading_ = leading;
    BinSettings s = base_;
    // the dimension asked for, else the metadata's (our 2-D deck writes it), else the data's
    int asked = opt_.dimension.value_or(0);
    if (!asked && meta_ && meta_->has(io::key::dimension)) asked = meta_->unit_system().dimension;
    const bool shells = opt_.cylinder_axis.has_value();
    if (shells) check_axis_in_box(first);
    s.plane = shells ? binning::cylinder_plane(first, asked) : find_plane(first, opt_.normal_axis, asked);
    const core::Units units = resolve_units(first);
    s.classes = shells ? binning::resolve_cylinder_walls(s.classes, axis(), first) : resolve_wall_types(s.classes, first);
    const binning::FrameCarries carried = binning::frame_carries(s.classes, first, s.plane.dimension);
    const std::string where = first.header.where();
    const std::string per = s.plane.dimension == 2 ? "areas" : "volumes";
    // the solid density: given, else the grains' own (lj, 2-D: no default applies), else the SI default
    const Given rho_given = opt_.rho_s > 0 ? Given::option : meta_ && meta_->has(io::key::rho_s_kg_per_m3) ? Given::metadata : Given::none;
    const bool units_said = opt_.units || !first.header.units.empty() || (meta_ && meta_->has(io::key::units));
    if (carried.density && units == core::Units::si && s.plane.dimension == 3 && !units_said &&
        !(*carried.density > plausible_density_lo && *carried.density < plausible_density_hi) && !opt_.trust_rho_s)
      throw core::InputError(where + ": the grains' masses over their volumes give a solid density of " + num(*carried.density) +
                                 ", no solid's in kg/m^3: SI is assumed (the dump has no ITEM: UNITS), are these lj units?",
                             core::Remedy::give_units);
    if (rho_given != Given::none) {
      rho_source_ = core::check_given(s.rho_s, rho_given, carried.density, opt_.trust_rho_s,
                                      {"the solid density", "the grains' masses over their " + per, where, density_tolerance,
                                       core::Remedy::drop_or_trust_density, opt_.meta})
                        .source;
    } else if (units == core::Units::lj || s.plane.dimension == 2) {  // no SI 3-D default applies: the grains' own
      s.rho_s = density_of_grains(first, s.plane.dimension, units == core::Units::lj ? "lj units" : "a 2-D run");
      rho_source_ = "the grains' masses over their " + per + " (" + num(s.rho_s) + ")";
    } else if (!carried.density) {
      rho_source_ = "the SI default (" + num(s.rho_s) + "; no mass column to check it)";
    } else if (agree(s.rho_s, *carried.density, density_tolerance)) {
      rho_source_ = "the SI default (" + num(s.rho_s) + "; agrees with the grains' masses over their volumes, " + num(*carried.density) + ")";
    } else {  // a default the data contradict is not used: the grains' own
      rho_source_ = "the grains' masses over their volumes (" + num(*carried.density) + "; the SI default " + num(s.rho_s) + " contradicted)";
      s.rho_s = *carried.density;
    }
    // the grain diameter: given, else the mean of the first frame's grains (walls are of the same material)
    double d = opt_.d;
    Given d_given = d > 0 ? Given::option : Given::none;
    if (d <= 0 && meta_ && meta_->has(io::key::d_m)) d = meta_->number(io::key::d_m), d_given = Given::metadata;
    if (d <= 0) {
      double sum = 0;
      for (double di : first.diameter) sum += di;
      d = first.size() ? sum / first.size() : 0;
      d_source_ = "the first frame's grains' mean diameter (" + num(d) + ")";
    } else {
      d_source_ = core::check_given(d, d_given, carried.mean_diameter, opt_.trust_d,
                                    {"the grain diameter d", "the flowing grains' mean diameter", where, diameter_tolerance,
                                     core::Remedy::drop_or_trust_diameter, opt_.meta})
                      .source;
    }
    if (!(d > 0)) throw core::InputError(first.header.where() + ": cannot determine the mean diameter d");
    // the time step: ITEM: TIME gives the frames' times; a dt given as well is checked against the spacing
    // of the first two frames (collect), the first that differ in timestep
    dt_given_ = opt_.dt > 0 ? Given::option : meta_ && meta_->has(io::key::dt_s) ? Given::metadata : Given::none;
    dt_ = s.dt;
    has_time_ = first.header.has_time;
    where_ = where;
    if (has_time_ && dt_given_ != Given::none)
      dt_source_ = "ITEM: TIME (the frames' own times; " + core::given_label(dt_given_, {}) + " dt " + num(s.dt) +
                   (opt_.trust_dt ? " trusted where the frames' spacing differs)" : " agrees with the frames' spacing, or the run is refused)");
    else if (has_time_)
      dt_source_ = "ITEM: TIME (the frames' own times)";
    else if (dt_given_ != Given::none)
      dt_source_ = core::given_label(dt_given_, {}) + " (" + num(s.dt) + "; the dump has no ITEM: TIME)";
    s.layer_width = opt_.layer_width_d * d;
    if (shells) return begin_shells(first, s, d, units);
    // no top wall (a base alone, as on an incline): the top is the flow's free surface, found per frame
    const bool free_top = !s.flat_walls && s.classes.top_wall_types.empty();
    if (free_top) s.free_surface_skip = 2 * d;
    s.n_layers = 1;
    const double zb = LayerBinner(s).wall_heights(first).bottom;
    const double z0 = s.origin == Origin::bottom_wall ? zb : first.header.box.lo[2];
    s.n_layers = opt_.n_layers > 0 ? opt_.n_layers
                                   : static_cast<int>(std::ceil((first.header.box.hi[2] - z0) / s.layer_width));
    if (s.n_layers <= 0) throw core::InputError(first.header.where() + ": the bottom wall is at or above the box top");
    if (s.n_layers > 1'000'000) throw core::UsageError("more than 10^6 layers: check the layer width");
    bin_ = [b = LayerBinner(s)](const dump::Frame& f) { return b.bin(f); };
    n_layers_ = s.n_layers;

    io::LayerFileHeader h;
    h.layer_width = s.layer_width;
    h.n_layers = s.n_layers;
    h.free_surface = free_top;
    auto& a = h.attributes;
    a.set(io::key::weighting, to_string(s.weighting));
    if (free_top)
      a.set(io::key::top_boundary, "free surface (no top wall): per frame free_surface_z, where the layers' packing "
                                   "fraction first falls below half its mean between 2 d above the base and the grains' "
                                   "median height; wall_top_z is the box top");
    a.set(io::key::grid_origin, s.origin == Origin::box_bottom ? "box bottom"
                                  : s.flat_walls         ? "bottom wall plane"
                                                         : "bottom wall surface, mean(z+R)");
    a.set("wall_faces", s.flat_walls ? "the wall planes"
                                              : "mean z+R of the bottom wall's grains within one diameter of its highest, "
                                                "mean z-R of the top wall's within one of its lowest");
    if (s.flat_walls) {
      a.set("flat_walls_m", core::shortest(s.flat_walls->at(0)) + " " + core::shortest(s.flat_walls->at(1)));
    } else {
      a.set(io::key::bottom_wall_types, s.classes.bottom_wall_types.empty() ? "none" : join(s.classes.bottom_wall_types));
      a.set(io::key::top_wall_types, s.classes.top_wall_types.empty() ? "none" : join(s.classes.top_wall_types));
    }
    if (s.plane.dimension == 2)
      a.set("plane", std::string("disks in the dump's ") + dump::dump_axis_name(opt_.normal_axis, 1 - s.plane.out_of_plane) + "-" +
                         dump::dump_axis_name(opt_.normal_axis, 2) + " plane; packing fraction = area fraction from the chords at "
                         "each layer's mid-line, stresses per unit length (N/m), densities per area");
    a.set("stress_kinetic", "from velocity fluctuations about the interpolated layer mean");
    open_output(h, s, d, units, first);
  }

  // the header items of every geometry (the geometry's own are set before: the metadata's keys come last and
  // never override them), and the writer
  void open_output(io::LayerFileHeader& h, const BinSettings& s, double d, core::Units units, const dump::Frame& first) {
    h.provenance = prov_;
    auto& a = h.attributes;
    a.set(io::key::layer_width_m, core::shortest(s.layer_width));
    a.set(io::key::layer_width_d, core::shortest(opt_.layer_width_d));
    a.set(io::key::n_layers, std::to_string(h.n_layers));
    if (units == core::Units::lj) a.set(io::key::units, "lj");  // absent: SI
    if (s.plane.dimension == 2) a.set(io::key::dimension, "2");  // absent: 3
    a.set(io::key::d_m, core::shortest(d));
    a.set(io::key::rho_s_kg_per_m3, core::shortest(s.rho_s));
    a.set(io::key::rho_s_source, rho_source_);
    a.set(io::key::d_source, d_source_);
    if (!dt_source_.empty()) a.set(io::key::dt_source, dt_source_);
    a.set(io::key::box_x_m, core::shortest(first.header.box.length(0)));
    a.set(io::key::box_y_m, core::shortest(first.header.box.length(1)));
    a.set(io::key::box_z_lo_m, core::shortest(first.header.box.lo[2]));
    a.set(io::key::box_z_hi_m, core::shortest(first.header.box.hi[2]));
    a.set(io::key::flow_types, s.classes.flow_types.empty() ? "all non-wall" : join(s.classes.flow_types));
    a.set("stress_contact", s.stress ? "per-atom virial (LAMMPS stress/atom), xy xz yz = dx*fy dx*fz dy*fz"
                                              : "not computed (no stress asked for)");
    a.set("stress_sign", "Cauchy (compression negative)");
    // the layers' frame: x, y, z are the dump's axes in this order (z the layers' normal); vectors in
    // the flow metadata are given in the layers' frame from here on, the dump's kept beside
    const int na = opt_.normal_axis;
    a.set(io::key::gradient_axis, dump::axis_name(na));
    a.set("layer_frame_axes", std::string("x y z = the dump's ") + dump::dump_axis_name(na, 0) + " " +
                                           dump::dump_axis_name(na, 1) + " " + dump::dump_axis_name(na, 2));
    if (meta_ && meta_->has(io::key::gravity_m_per_s2) && opt_.normal_axis != 2) {
      const auto g = io::parse_vector3(meta_->text(io::key::gravity_m_per_s2), opt_.meta + ": gravity_m_per_s2");
      const auto gl = dump::to_layer_frame(g, opt_.normal_axis);
      a.set(io::key::gravity_m_per_s2, core::shortest(gl[0]) + " " + core::shortest(gl[1]) + " " + core::shortest(gl[2]));
      a.set(io::key::gravity_dump_frame_m_per_s2, meta_->text(io::key::gravity_m_per_s2));
    }
    if (leading_.count > 0)
      a.set("frames_without_grains_skipped", std::to_string(leading_.count) + " (timesteps " +
                                                 std::to_string(leading_.first_timestep) + " to " +
                                                 std::to_string(leading_.last_timestep) + ", before the first grains)");
    if (!opt_.selection_text.empty()) a.set("frame_selection", opt_.selection_text);
    if (meta_)  // the flow's metadata, carried forward for later tools (keys set above win)
      for (const auto& entry : meta_->entries())
        if (!a.has(entry.first)) a.set(entry.first, entry.second);
    writer_ = io::open_layer_writer(opt_.output, h, io::WriterOptions{opt_.threads > 1});
  }

  LayerFrame analyse(const dump::Frame& f) const override { return bin_(f); }
  void collect(LayerFrame&& r) override {
    check_time_step(r);
    writer_->write(r);
  }
  void finish() override { writer_->close(); }
  int n_layers() const { return n_layers_; }
  const analysis::LeadingFrames& leading() const { return leading_; }

 private:
  const BinOptions& opt_;
  const core::Provenance& prov_;
  BinSettings base_;
  std::optional<io::Header> meta_;
  std::string rho_source_, d_source_, dt_source_;  // where rho_s, d and dt came from (the output's metadata)
  // a given dt against ITEM: TIME: the first frame's timestep and time, until a second one checks it
  Given dt_given_ = Given::none;
  double dt_ = 0;
  bool has_time_ = false, dt_checked_ = false;
  std::optional<std::pair<std::int64_t, double>> first_time_;
  std::string where_;
  void check_time_step(const LayerFrame& r) {
    if (!has_time_ || dt_given_ == Given::none || dt_checked_ || opt_.trust_dt) return;
    if (!first_time_) {
      first_time_ = {r.timestep, r.time};
      return;
    }
    if (r.timestep == first_time_->first) return;
    dt_checked_ = true;
    const double spacing = (r.time - first_time_->second) / static_cast<double>(r.timestep - first_time_->first);
    core::check_given(dt_, dt_given_, spacing, false,
                      {"the time step", "ITEM: TIME's spacing over the first two frames", where_, time_step_tolerance,
                       core::Remedy::drop_or_trust_time_step, opt_.meta});
  }
  std::function<LayerFrame(const dump::Frame&)> bin_;  // the planar layers' or the cylindrical shells' binner
  std::unique_ptr<io::LayerWriter> writer_;
  int n_layers_ = 0;
  analysis::LeadingFrames leading_;
};


// The cylinder's axis: as asked, else the metadata's (a deck that writes geometry = cylindrical shells and the
// axis, as in.annulus does); an axis asked that the metadata contradict is refused, as is metadata that say
// cylindrical without an axis.
std::optional<std::array<double, 2>> resolve_cylinder_axis(const std::optional<std::array<double, 2>>& asked,
                                                           const std::optional<io::Header>& meta, const std::string& meta_path) {
  if (!meta || !meta->has(io::key::geometry)) return asked;
  const std::string geometry = meta->text(io::key::geometry);
  if (geometry != io::geometry_cylindrical) {
    if (asked) throw core::UsageError(meta_path + ": the metadata say the scene is " + geometry + ", not cylindrical shells about an axis");
    return asked;
  }
  if (!meta->has(io::key::axis_x_m) || !meta->has(io::key::axis_y_m))
    throw core::InputError(meta_path + ": geometry " + geometry + " without axis_x_m and axis_y_m");
  const std::array<double, 2> axis{meta->number(io::key::axis_x_m), meta->number(io::key::axis_y_m)};
  if (asked && (std::abs((*asked)[0] - axis[0]) > 1e-9 * (1 + std::abs(axis[0])) ||
                std::abs((*asked)[1] - axis[1]) > 1e-9 * (1 + std::abs(axis[1]))))
    throw core::UsageError(meta_path + ": the metadata put the axis at (" + num(axis[0]) + ", " + num(axis[1]) + ") m, not at the (" +
                           num((*asked)[0]) + ", " + num((*asked)[1]) + ") asked");
  return axis;
}

}  // namespace

BinSummary run_bin(const BinOptions& asked_opt, const core::Provenance& prov,
                   std::function<void(const core::Progress&)> progress) {
  if (asked_opt.inputs.empty()) throw core::UsageError("no input dump files given");
  std::optional<io::Header> meta;
  if (!asked_opt.meta.empty()) meta = io::read_metadata(asked_opt.meta);
  BinOptions opt = asked_opt;
  opt.cylinder_axis = resolve_cylinder_axis(asked_opt.cylinder_axis, meta, asked_opt.meta);
  // the dumps a pattern names, once: checked against the outputs, then read
  const std::vector<std::string> dumps = dump::expand_inputs(opt.inputs);
  {
    io::RunFiles files{dumps, {opt.output}, {}};
    if (!opt.meta.empty()) files.inputs.push_back(opt.meta);
    io::refuse_outputs_onto_inputs(files);
  }
  if (!(opt.layer_width_d > 0)) throw core::UsageError("the layer width must be positive");

  BinSettings s;
  s.weighting = opt.weighting;
  s.origin = opt.origin;
  s.rho_s = opt.rho_s > 0 ? opt.rho_s : (meta && meta->has(io::key::rho_s_kg_per_m3) ? meta->number(io::key::rho_s_kg_per_m3) : 2500);
  s.dt = opt.dt > 0 ? opt.dt : (meta && meta->has(io::key::dt_s) ? meta->number(io::key::dt_s) : 0);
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
    if (s.classes.flow_types.empty() && meta->has(io::key::flow_types)) s.classes.flow_types = meta->integers(io::key::flow_types);
    if (!walls_given && !s.flat_walls) {
      if (meta->has(io::key::bottom_wall_types)) s.classes.bottom_wall_types = meta->integers(io::key::bottom_wall_types);
      if (meta->has(io::key::top_wall_types)) s.classes.top_wall_types = meta->integers(io::key::top_wall_types);
    }
  }
  dump::ReaderOptions ro;
  ro.stress_prefix = opt.stress_prefix;
  ro.require_stress = !opt.no_stress;
  ro.binary_columns = opt.binary_columns;
  ro.normal_axis = opt.normal_axis;
  ro.positions = opt.cylinder_axis.has_value();
  if (opt.cylinder_axis && (!opt.flat_walls.empty() || opt.origin == Origin::box_bottom))
    throw core::UsageError("cylindrical shells take no flat walls and no layer origin");
  dump::DumpSeries series(dumps, ro);
  BinAnalysis an(opt, prov, s, std::move(meta));
  analysis::LoopOptions lo;
  lo.threads = opt.threads;
  lo.progress = std::move(progress);
  lo.select = bin_frame_selection(opt, s.dt);
  const analysis::LoopCounts counts = analysis::run_frame_loop(series, an, lo);
  BinSummary sum;
  sum.frames = counts.used;
  sum.skipped = series.frames_skipped();
  sum.not_selected = counts.not_selected;
  sum.without_grains = counts.leading.count;
  sum.n_layers = an.n_layers();
  return sum;
}

}  // namespace ngf::tools
