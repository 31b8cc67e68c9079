#pragma once
// One LAMMPS dump snapshot, stored column-wise (only the columns the analysis needs).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/number.hpp"

namespace ngf::dump {

struct Box {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  std::string boundary;  // e.g. "pp pp ff"
  double length(int axis) const { return hi[axis] - lo[axis]; }
};

struct FrameHeader {
  std::int64_t timestep = 0;
  bool has_time = false;  // LAMMPS "ITEM: TIME" (dump_modify time yes)
  double time = 0.0;
  std::int64_t natoms = 0;
  Box box;
  std::string units;                 // "ITEM: UNITS" (dump_modify units yes): lj, si, metal, ...; empty if absent
  std::vector<std::string> columns;  // names from "ITEM: ATOMS"
  std::string source;                // file name for messages
  std::int64_t line = 0;             // line of the frame's first header item (text), 0 for binary
  std::int64_t body_line = 0;        // line of the first atom row (text)
  std::int64_t index = 0;            // frame number within the whole series, from 0
  std::string where() const;         // "file:line" or "file: frame N"
};

// Where each needed quantity sits in the row; -1 when absent.
struct ColumnMap {
  enum class Height { plain, unwrapped, scaled };
  int id = -1, type = -1, diameter = -1, radius = -1, mass = -1, z = -1;
  Height height = Height::plain;
  int vx = -1, vy = -1, vz = -1;
  // the in-plane coordinates (the layers' frame x and y), when asked for (ReaderOptions::positions)
  int x = -1, y = -1;
  bool x_scaled = false, y_scaled = false;
  std::array<int, 6> stress{-1, -1, -1, -1, -1, -1};  // xx yy zz xy xz yz
  bool has_stress() const { return stress[0] >= 0; }
};

struct Frame {
  FrameHeader header;
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<double> diameter;  // always filled (from radius if needed)
  std::vector<double> mass;      // empty when the dump has no mass column
  std::vector<double> z;         // box coordinates (scaled heights converted)
  std::vector<double> x, y;      // the in-plane coordinates, filled only when asked for (ReaderOptions::positions)
  std::vector<double> vx, vy, vz;
  std::array<std::vector<double>, 6> stress;  // per-atom stress*volume (LAMMPS stress/atom), empty if absent
  std::size_t size() const { return id.size(); }

  // parse_frame's working state, kept so that a reused Frame parses without allocating and maps
  // the columns only when the ATOMS header changes.
  struct ParseCache {
    std::vector<std::string> columns;  // the header the map was made for
    ColumnMap map;
    bool valid = false;
    std::vector<double> id, type;  // integers as parsed, checked after the row loop
    std::vector<double*> dest;     // destination per column, nullptr = check only
    std::vector<core::ColumnHint> hints;  // per column, for core::scan_number
    std::string boundary_in, boundary_out;  // the box's boundary text and its permutation (axis x or y)
  } cache;
};

// The layers' frame against the dump's: the layers are normal to the dump's axis normal_axis (0, 1, 2
// for x, y, z), which becomes z; the swap of two axes does it (y: x z y; x: z y x; z: unchanged).
// Internal axis i is the dump's axis_permutation(a)[i] (a swap: its own inverse).
std::array<int, 3> axis_permutation(int normal_axis);
// "x", "y" or "z": the dump's name of its axis a (0, 1, 2)
inline const char* axis_name(int a) {
  static const char* const names[3] = {"x", "y", "z"};
  return names[a];
}
// the dump's name of the layers' frame axis a
inline const char* dump_axis_name(int normal_axis, int a) { return axis_name(axis_permutation(normal_axis)[a]); }
// A vector in the layers' frame from the dump's (and back: the permutation is a swap).
std::array<double, 3> to_layer_frame(const std::array<double, 3>& v, int normal_axis);

struct ReaderOptions {
  std::string stress_prefix;               // e.g. "c_stress" for c_stress[1..6]; empty: first c_*[1] set
  bool require_stress = true;
  int normal_axis = 2;                     // the dump's axis the layers are normal to (0 x, 1 y, 2 z)
  bool positions = false;                  // also read the in-plane coordinates (cylindrical cells about the normal)
  std::vector<std::string> binary_columns;  // column names for binary dumps without a column header
  std::int64_t max_atoms = 1'000'000'000;   // refuse larger headers before allocating
};

ColumnMap map_columns(const std::vector<std::string>& columns, const ReaderOptions& opt, const std::string& where);

}  // namespace ngf::dump
