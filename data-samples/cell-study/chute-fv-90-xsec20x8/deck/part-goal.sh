#!/usr/bin/env bash
# The goal of a sampled flow, checked after every part (part-done.sh): simulate only as long as the
# scene calls for.
#   part-goal.sh BUILD_DIR MIN_WINDOW MIN_STRAIN [MAX_SHORT [MIN_SPAN_D]]
# Creates chain/goal_met when the parts sampled so far span at least MIN_WINDOW (in d/V0, V0 =
# sqrt(6 P0/(pi rho_s)), P0 = kn/(kappa d)) and at most MAX_SHORT (default 0) of the layers outside the
# wall exclusion have accumulated less than MIN_STRAIN over them (ngf-average's strain flag, bit 2).
# With MIN_SPAN_D > 0 the second condition is instead that the unflagged layers span at least
# MIN_SPAN_D grain diameters (lowest to highest, plus one layer, as long-status measures it): a gravity
# flow's creeping zone never reaches the strain, but the span it is meant to resolve does.
# Where the slowest layers never get there (a chute's creeping core), the scale's step cap ends
# sampling instead. Writes its reckoning to stdout (chain/goal.log).
set -euo pipefail
build=$1 min_window=$2 min_strain=$3 max_short=${4:-0} min_span=${5:-0}
ls parts/part-*.bins.h5 > /dev/null 2>&1 || exit 0
"$build/ngf-average" -q --min-strain "$min_strain" parts/part-*.bins.h5 -o chain/goal.profile.tsv
goal='
  {f = $(col["flags"]); if (!flagged(f, FLAG_WALL) && !flagged(f, FLAG_GRAINS)) {inner++; if (flagged(f, FLAG_STRAIN)) short++}}
  f == 0 {z = $(col["z_over_d"]); if (!u++ || z < zlo) zlo = z; if (u == 1 || z > zhi) zhi = z}
  END {
    window = window_dv0()
    if (span_goal > 0) {
      span = u ? zhi - zlo + meta["layer_width_d"] : 0
      printf "window %.0f d/V0 (goal %g), inner layers %d, unflagged span %.4g d (goal >= %g)\n", window, w, inner, span, span_goal
      exit !(window >= w && span >= span_goal && inner > 0)
    }
    printf "window %.0f d/V0 (goal %g), inner layers %d, short of strain %d (goal <= %d)\n", window, w, inner, short, ms
    exit !(window >= w && short + 0 <= ms && inner > 0)
  }'
if awk -v w="$min_window" -v ms="$max_short" -v span_goal="$min_span" -f "$(dirname "$0")/table.awk" -f <(printf %s "$goal") chain/goal.profile.tsv; then
  touch chain/goal_met
fi
exit 0
