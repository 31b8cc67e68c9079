// libFuzzer target: the dump reader (text, .gz, .zst by content; binary when the first input byte is
// odd) and the layer binning of every frame it accepts. Any input must end in a typed error or a
// result, never a crash, a hang, or a sanitizer report.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "binning/layers.hpp"
#include "core/error.hpp"
#include "dump/reader.hpp"
#include "dump/series.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool binary = data[0] & 1;
  const std::string path = "/dev/shm/ngf-fuzz-dump." + std::to_string(::getpid()) + (binary ? ".bin" : ".txt");
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    ngf::dump::ReaderOptions ro;
    ro.require_stress = (data[0] & 2) != 0;
    ro.max_atoms = 100000;  // keep allocations of hostile headers small while fuzzing
    ngf::dump::DumpSeries series({path}, ro);
    ngf::dump::RawFrame raw;
    ngf::dump::Frame frame;
    ngf::binning::BinSettings bs;
    bs.layer_width = 0.5;
    bs.n_layers = 8;
    bs.stress = ro.require_stress;
    bs.dt = 1;
    bs.origin = ngf::binning::Origin::box_bottom;
    ngf::binning::LayerBinner binner(bs);
    for (int k = 0; k < 16 && series.next(raw); ++k) {
      ngf::dump::parse_frame(raw, ro, frame);
      (void)binner.bin(frame);
    }
  } catch (const ngf::core::Error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
