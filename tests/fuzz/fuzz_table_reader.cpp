// libFuzzer target: the readers of the tools' text inputs — TSV tables (profiles, layer streams),
// parameter files, and ngf-bin's TSV layer stream — on arbitrary bytes, passed in memory
// (io::bytes_source: plain, gzip or zstd by content, as for a file).
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/byte_source.hpp"
#include "io/layer_reader.hpp"
#include "io/parameters.hpp"
#include "io/table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)ngf::io::read_table(*ngf::io::bytes_source("fuzz.tsv", bytes));
  } catch (const ngf::core::Error&) {
  }
  try {
    (void)ngf::io::read_parameters(*ngf::io::bytes_source("fuzz.tsv", bytes));
  } catch (const ngf::core::Error&) {
  }
  try {
    (void)ngf::io::read_layer_series(*ngf::io::bytes_source("fuzz.tsv", bytes));
  } catch (const ngf::core::Error&) {
  }
  return 0;
}
