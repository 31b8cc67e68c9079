#pragma once
// Writers for ngf-bin's per-frame layer data: HDF5 (bulk, default for files) or a TSV stream (for
// pipes, "-o -"). Both carry the same attributes and fields; schema in README ("ngf-bin output").
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/layer_schema.hpp"
#include "core/provenance.hpp"

#include "io/header.hpp"

namespace ngf::io {

struct LayerFileHeader {
  core::Provenance provenance;
  Header attributes;  // numbers as text
  double layer_width = 0;
  int n_layers = 0;
  bool free_surface = false;  // write each frame's free_surface_z
  LayerGeometry geometry = LayerGeometry::planar;  // the fields' names (and the TSV's layer coordinate, r for shells)
};

class LayerWriter {
 public:
  virtual ~LayerWriter() = default;
  virtual void write(const LayerFrame& frame) = 0;
  // Completes the output (renames a file into place); without it nothing is left behind.
  virtual void close() = 0;
};

// How the writer may use the machine. background: HDF5 chunks are compressed and written on a thread
// of the writer's own, so the caller goes on meanwhile (a second core's work: off for a one-thread run).
struct WriterOptions {
  bool background = false;
};

// path "-": TSV on stdout; *.h5 / *.hdf5: HDF5; anything else: TSV file.
std::unique_ptr<LayerWriter> open_layer_writer(const std::string& path, const LayerFileHeader& header,
                                               const WriterOptions& options = {});

}  // namespace ngf::io
