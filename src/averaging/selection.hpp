#pragma once
// Which frames to average: an index range, a time window, or the steady part found from the data.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "io/layer_reader.hpp"

namespace ngf::averaging {

struct FrameRange {
  std::size_t first = 0, last = 0;  // [first, last)
  std::string reason;               // for the header: what was asked and what it gave
  std::size_t stride = 1;           // every stride-th frame of [first, last)
};

// Frames by index: A:B or A:B:S (0-based, B exclusive, either may be empty, negative counts from the
// end; S > 0 takes every S-th frame).
struct FrameSpec {
  std::optional<long long> first, last;
  std::size_t stride = 1;
  std::string text;  // as written, for the profile's header
};
// nullopt when spec is not of that form (the caller names the option).
std::optional<FrameSpec> parse_frame_spec(const std::string& spec);
FrameRange frame_range(const FrameSpec& spec, std::size_t frames);

// Frames by time: T0:T1 in seconds of the dump's time (either may be empty).
struct TimeWindow {
  std::optional<double> t0, t1;
  std::string text;
};
std::optional<TimeWindow> parse_time_window(const std::string& spec);
FrameRange select_time_window(const TimeWindow& window, const std::vector<double>& time);

// The frames first, first + stride, ... < last of s, as a series of their own (the accuracy study
// thins a densely sampled run to see where frames stop being independent).
io::LayerSeries thin_frames(const io::LayerSeries& s, std::size_t first, std::size_t last, std::size_t stride);

// MSER-5 truncation point (White 1997): the start that minimises the squared standard error of the
// remaining mean, searched over the first half, on batches of 5 values. Returns an index into x.
std::size_t mser_truncation(std::span<const double> x);

// Steady part of frames [first, last): the largest MSER-5 truncation of the wall gap, the mean
// sigma_zz between the walls (the wall load) and the mean flow velocity.
FrameRange detect_steady(const io::LayerSeries& s, std::size_t first, std::size_t last);

}  // namespace ngf::averaging
