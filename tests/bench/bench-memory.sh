#!/usr/bin/env bash
# Memory stays bounded on long dumps: streams a synthetic LAMMPS dump, generated on the fly (never
# stored), through ngf-bin for 1x, 4x and 16x as many frames and prints the peak RSS of each run.
# The default largest stream is ~3 GB of text. Usage: tests/bench/bench-memory.sh BUILD_DIR [FRAMES]
set -eu
build=${1:-build}
base=${2:-200}
gen() {  # frames: 4000 grains per frame, 16 columns
  awk -v frames="$1" 'BEGIN {
    srand(7); n = 4000
    for (f = 0; f < frames; f++) {
      printf "ITEM: TIMESTEP\n%d\nITEM: TIME\n%.6g\nITEM: NUMBER OF ATOMS\n%d\n", f * 100, f * 1e-3, n
      printf "ITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.02\n"
      printf "ITEM: ATOMS id type diameter mass x y z vx vy vz c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]\n"
      for (i = 1; i <= n; i++) {
        t = (i <= 200) ? 2 : 1; z = (t == 2) ? 0.0004 : 0.0008 + 0.018 * rand()
        printf "%d %d 0.0008 6.7e-10 %.6f %.6f %.6f %.4f %.4f %.4f -1e-9 -1e-9 -1e-9 1e-10 1e-10 1e-10\n",
          i, t, 0.01 * rand(), 0.01 * rand(), z, rand(), rand() - 0.5, rand() - 0.5
      }
    }
  }'
}
printf "| frames | bytes streamed | peak RSS (MB) | wall s |\n|---|---|---|---|\n"
for k in 1 4 16; do
  frames=$((base * k))
  stats=$( { gen "$frames" | tee >(wc -c > /tmp/ngf-bench-bytes) | /usr/bin/time -f "%M %e" "$build/ngf-bin" -q \
      --wall-types 2 --rho-s 2500 - -o /dev/null; } 2>&1 | tail -1)
  sleep 0.2
  printf "| %d | %s | %s | %s |\n" "$frames" "$(cat /tmp/ngf-bench-bytes)" "$(awk '{printf "%.1f", $1/1024}' <<<"$stats")" \
    "$(awk '{print $2}' <<<"$stats")"
done
