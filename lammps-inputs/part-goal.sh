#!/usr/bin/env bash
# The goal of a sampled flow, checked after every part (part-done.sh): simulate only as long as the
# scene calls for.
#   part-goal.sh BUILD_DIR MIN_WINDOW MIN_STRAIN [MAX_SHORT [MIN_SPAN_D]]
# Creates chain/goal_met when the parts sampled so far span at least MIN_WINDOW (in d/V0, core/material.hpp) and at most MAX_SHORT (default 0) of the layers outside the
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
# the reckoning and the verdict are ngf-study goal's (study/sampling_goal.hpp): exit 0 met, 3 not yet
rc=0
"$build/ngf-study" goal chain/goal.profile.tsv --window "$min_window" --max-short "$max_short" --min-span "$min_span" || rc=$?
case $rc in
  0) touch chain/goal_met ;;
  3) ;;
  *) exit "$rc" ;;
esac
exit 0
