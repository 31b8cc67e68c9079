// libFuzzer target: the readers of the tools' text inputs — TSV tables (profiles, layer streams),
// parameter files, and ngf-bin's TSV layer stream — on arbitrary bytes.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "io/layer_reader.hpp"
#include "io/parameters.hpp"
#include "io/table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = "/dev/shm/ngf-fuzz-table." + std::to_string(::getpid()) + ".tsv";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    (void)ngf::io::read_table(path);
  } catch (const ngf::core::Error&) {
  }
  try {
    (void)ngf::io::read_parameters(path);
  } catch (const ngf::core::Error&) {
  }
  try {
    (void)ngf::io::read_layer_series(path);
  } catch (const ngf::core::Error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
