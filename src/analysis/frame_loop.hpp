#pragma once
// The one frame loop: read, per-frame hook, finish. Tools supply a FrameAnalysis; the loop parses
// and analyses frames on worker threads (frames are independent) and hands results back in frame
// order, so the output does not depend on the number of threads.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "dump/series.hpp"

namespace ngf::analysis {

// The frames before the first the analysis can use (a pour's, before its first grains): left out,
// counted, and told to the analysis before it begins.
struct LeadingFrames {
  std::int64_t count = 0;
  std::int64_t first_timestep = 0, last_timestep = 0;
};

template <class Result>
class FrameAnalysis {
 public:
  virtual ~FrameAnalysis() = default;
  // Whether a frame before the first one used has nothing to analyse (it is then left out).
  virtual bool nothing_to_analyse(const dump::Frame&) const { return false; }
  // Called once, on the first frame it can use, before any analyse(); leading: the frames left out before it.
  virtual void begin(const dump::Frame& first, const LeadingFrames& leading) = 0;
  // Thread-safe: called concurrently on different frames.
  virtual Result analyse(const dump::Frame& frame) const = 0;
  // Called in frame order on the calling thread.
  virtual void collect(Result&& result) = 0;
  virtual void finish() = 0;
};

using core::Progress;

struct LoopOptions {
  int threads = 1;
  std::function<void(const Progress&)> progress;  // called on the calling thread; may be empty
  // a selection of frames by their header and their index in the input (0-based): false leaves the
  // frame out before it is parsed; empty: every frame
  std::function<bool(const dump::FrameHeader&, std::int64_t index)> select;
};

// What the loop left out, for the output's header and the user.
struct LoopCounts {
  std::int64_t used = 0;         // frames analysed
  std::int64_t not_selected = 0; // left out by the selection
  LeadingFrames leading;         // left out before the first usable frame
};

template <class Result>
LoopCounts run_frame_loop(dump::DumpSeries& series, FrameAnalysis<Result>& analysis, const LoopOptions& opt) {
  const dump::ReaderOptions& ropt = series.options();
  dump::RawFrame raw;
  dump::Frame frame;
  LoopCounts counts;
  std::int64_t index = -1;
  auto next = [&](dump::RawFrame& r) {  // the next selected frame
    while (series.next(r)) {
      ++index;
      if (!opt.select || opt.select(r.header, index)) return true;
      ++counts.not_selected;
    }
    return false;
  };
  if (!next(raw)) throw core::InputError(index < 0 ? "no frames in the input" : "the selection leaves no frame of the input");
  dump::parse_frame(raw, ropt, frame);
  LeadingFrames& lead = counts.leading;
  while (analysis.nothing_to_analyse(frame)) {
    if (lead.count++ == 0) lead.first_timestep = frame.header.timestep;
    lead.last_timestep = frame.header.timestep;
    if (!next(raw))
      throw core::InputError(frame.header.source + ": none of the " + std::to_string(lead.count) +
                             " frames has grains to analyse (timesteps " + std::to_string(lead.first_timestep) + " to " +
                             std::to_string(lead.last_timestep) + ")");
    dump::parse_frame(raw, ropt, frame);
  }
  analysis.begin(frame, lead);
  Progress prog;
  prog.bytes_total = series.bytes_total();
  auto report = [&] {
    ++prog.frames;
    ++counts.used;
    if (!opt.progress) return;
    prog.bytes_done = series.bytes_done();
    opt.progress(prog);
  };
  analysis.collect(analysis.analyse(frame));
  report();

  const int workers = opt.threads > 1 ? opt.threads : 0;
  if (workers == 0) {
    while (next(raw)) {
      dump::parse_frame(raw, ropt, frame);
      analysis.collect(analysis.analyse(frame));
      report();
    }
    analysis.finish();
    return counts;
  }

  struct Slot {
    dump::RawFrame raw;
    std::optional<Result> result;
    std::exception_ptr error;
    bool done = false;
  };
  std::mutex mu;
  std::condition_variable cv_work, cv_done;
  std::deque<Slot*> todo;
  std::deque<std::unique_ptr<Slot>> window;  // in frame order
  std::vector<std::unique_ptr<Slot>> spare;
  bool closing = false;
  // Frames in flight: enough to ride out the scheduler's time slices (with 2 per worker the two cores
  // sat idle ~10 % of a bench run), bounded in bytes too (the blocks that hold them stay in memory).
  const std::size_t max_window = static_cast<std::size_t>(8 * workers + 2);
  const std::size_t min_window = static_cast<std::size_t>(2 * workers + 2);
  constexpr std::size_t max_buffered_bytes = std::size_t{256} << 20;
  std::size_t buffered_bytes = 0;  // of the window's frames' rows

  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      dump::Frame local;  // reused: no per-frame reallocation once sizes settle
      for (;;) {
        Slot* s;
        {
          std::unique_lock lk(mu);
          cv_work.wait(lk, [&] { return closing || !todo.empty(); });
          if (todo.empty()) return;
          s = todo.front();
          todo.pop_front();
        }
        try {
          dump::parse_frame(s->raw, ropt, local);
          s->result.emplace(analysis.analyse(local));
        } catch (...) {
          s->error = std::current_exception();
        }
        {
          std::lock_guard lk(mu);
          s->done = true;
        }
        cv_done.notify_all();
      }
    });
  }
  auto stop = [&] {
    {
      std::lock_guard lk(mu);
      closing = true;
    }
    cv_work.notify_all();
    for (auto& t : pool) t.join();
  };
  // Collect the oldest frame once it is done; rethrows the first error in frame order.
  auto pop_oldest = [&] {
    std::unique_ptr<Slot> s;
    {
      std::unique_lock lk(mu);
      cv_done.wait(lk, [&] { return window.front()->done; });
      s = std::move(window.front());
      window.pop_front();
    }
    buffered_bytes -= s->raw.text().size();
    if (s->error) std::rethrow_exception(s->error);
    analysis.collect(std::move(*s->result));
    s->result.reset();
    s->done = false;
    spare.push_back(std::move(s));
    report();
  };
  try {
    for (;;) {
      std::unique_ptr<Slot> s;
      if (!spare.empty()) {
        s = std::move(spare.back());
        spare.pop_back();
      } else {
        s = std::make_unique<Slot>();
      }
      if (!next(s->raw)) break;
      buffered_bytes += s->raw.text().size();
      {
        std::lock_guard lk(mu);
        todo.push_back(s.get());
        window.push_back(std::move(s));
      }
      cv_work.notify_one();
      while (window.size() >= max_window || (window.size() >= min_window && buffered_bytes > max_buffered_bytes))
        pop_oldest();
    }
    while (!window.empty()) pop_oldest();
  } catch (...) {
    {
      std::lock_guard lk(mu);
      todo.clear();  // frames after the failing one are not needed
    }
    stop();
    throw;
  }
  stop();
  analysis.finish();
  return counts;
}

}  // namespace ngf::analysis
