#pragma once
// Writers for ngf-bin's per-frame layer data: HDF5 (bulk, default for files) or a TSV stream (for
// pipes, "-o -"). Both carry the same attributes and fields; schema in README ("ngf-bin output").
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/layer_schema.hpp"
#include "core/provenance.hpp"

namespace ngf::io {

struct LayerFileHeader {
  core::Provenance provenance;
  std::vector<std::pair<std::string, std::string>> attributes;  // key, value (numbers as text)
  double layer_width = 0;
  int n_layers = 0;
};

class LayerWriter {
 public:
  virtual ~LayerWriter() = default;
  virtual void write(const LayerFrame& frame) = 0;
  // Completes the output (renames a file into place); without it nothing is left behind.
  virtual void close() = 0;
};

// path "-": TSV on stdout; *.h5 / *.hdf5: HDF5; anything else: TSV file.
std::unique_ptr<LayerWriter> open_layer_writer(const std::string& path, const LayerFileHeader& header);

}  // namespace ngf::io
