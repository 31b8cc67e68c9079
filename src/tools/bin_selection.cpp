// ngf-bin's frame selection (its --frames, --timesteps and --time-window).
#include "core/error.hpp"
#include "tools/bin_command.hpp"

namespace ngf::tools {

// The frame selection: by index in the input (0-based, last exclusive), by timestep (inclusive) and by
// time (s, inclusive; a frame without ITEM: TIME at timestep * dt).
std::function<bool(const dump::FrameHeader&, std::int64_t)> bin_frame_selection(const BinOptions& opt, double dt) {
  if (!opt.frames && !opt.timesteps && !opt.time_window) return {};
  if (opt.time_window && !(dt > 0))
    throw core::UsageError("a time window needs the frames' times: the dump has no ITEM: TIME here and no time step is known");
  return [opt, dt](const dump::FrameHeader& h, std::int64_t index) {
    if (const auto& f = opt.frames) {
      if (index < f->first || (f->last && index >= *f->last) || (index - f->first) % f->stride != 0) return false;
    }
    if (const auto& t = opt.timesteps) {
      if ((t->first && h.timestep < *t->first) || (t->last && h.timestep > *t->last)) return false;
    }
    if (const auto& w = opt.time_window) {
      const double time = h.has_time ? h.time : static_cast<double>(h.timestep) * dt;
      if ((w->t0 && time < *w->t0) || (w->t1 && time > *w->t1)) return false;
    }
    return true;
  };
}


}  // namespace ngf::tools
