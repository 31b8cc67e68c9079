// The floor for reading a text dump: every whitespace-separated token of a file parsed as a double
// with fast_float (the parser ngf-bin uses) and summed, one thread, no binning. ngf-bin's text
// throughput is quoted against it (tests/bench/bench-ngf-bin.sh).
//   ngf_bench_parse_floor FILE   -> prints the token count and the sum
#include <fast_float/fast_float.h>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ngf_bench_parse_floor FILE\n");
    return 2;
  }
  std::FILE* f = std::fopen(argv[1], "rb");
  if (!f) {
    std::perror(argv[1]);
    return 1;
  }
  std::vector<char> buf(1 << 22);
  std::size_t have = 0, tokens = 0;
  double sum = 0;
  for (;;) {
    const std::size_t got = std::fread(buf.data() + have, 1, buf.size() - have, f);
    const bool eof = got == 0;
    have += got;
    // parse up to the last whitespace (a token may straddle the chunk end)
    std::size_t end = have;
    if (!eof)
      while (end > 0 && buf[end - 1] != '\n' && buf[end - 1] != ' ') --end;
    const char* p = buf.data();
    const char* e = buf.data() + end;
    while (p < e) {
      while (p < e && (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')) ++p;
      if (p >= e) break;
      double x;
      const auto r = fast_float::from_chars(p, e, x);
      if (r.ec == std::errc()) {
        sum += x;
        ++tokens;
        p = r.ptr;
      }
      while (p < e && *p != ' ' && *p != '\n' && *p != '\t' && *p != '\r') ++p;  // words: skipped
    }
    std::copy(buf.data() + end, buf.data() + have, buf.data());
    have -= end;
    if (eof) break;
  }
  std::fclose(f);
  std::printf("%zu numbers, sum %.17g\n", tokens, sum);
  return 0;
}
