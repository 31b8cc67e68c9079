#pragma once
// Reads ngf-bin's per-frame layer data back (HDF5, or the TSV stream from a file or stdin) and merges
// parts of one run.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/byte_source.hpp"
#include "io/header.hpp"
#include "io/layer_schema.hpp"

namespace ngf::io {

struct LayerSeries {
  std::string source;                                            // file name(s), for messages
  Header attributes;                                             // ngf-bin's header (flow metadata included)
  double layer_width = 0;                                        // m
  int n_layers = 0;
  std::vector<std::int64_t> timestep, flow_grains;
  std::vector<double> time, wall_bottom_z, wall_top_z, origin_z;  // per frame
  // per frame, the wall faces the flow touches (LayerFrame); empty in files from before them
  std::vector<double> wall_bottom_face_z, wall_top_face_z;
  bool has_wall_faces() const { return !wall_bottom_face_z.empty(); }
  // per frame, a free top's surface height (frames/free_surface_z); empty where the top is a wall
  std::vector<double> free_surface_z;
  bool has_free_surface() const { return !free_surface_z.empty(); }
  // frame-major: field[f][frame * n_layers + k]; a field absent from the input (older files) is empty
  std::array<std::vector<double>, field_count> field;

  std::size_t frames() const { return timestep.size(); }
  // the attributes' key::geometry: cylindrical shells (ngf-bin --cylinder), else planar layers
  LayerGeometry geometry() const;
  bool has(Field f) const { return !field[f].empty(); }
  double at(Field f, std::size_t frame, int k) const { return field[f][frame * n_layers + k]; }
  // appends frame i of from (same layer grid) to this series
  void append_frame(const LayerSeries& from, std::size_t i);
};

// path ("-": stdin): HDF5 or the TSV stream, by content (gzip and zstd undone first on a stream).
LayerSeries read_layer_series(const std::string& path);
// The same from bytes (a pipe, a buffer: tests, fuzzers); HDF5 is read into memory and opened there.
LayerSeries read_layer_series(ByteSource& src);

// Concatenates parts of one run in timestep order. Parts must share the flow and the layer grid;
// frames repeated at a part boundary (same timestep) are kept once; overlapping parts are an error. A
// gap between consecutive parts (the next starts more than 1.5 frame intervals after the previous one
// ends: a part missing) is an error naming both parts and the frames missing, unless allow_gaps; then
// it is recorded in the attributes ("gaps").
LayerSeries merge_layer_series(std::vector<LayerSeries> parts, bool allow_gaps = false);

}  // namespace ngf::io
