#!/usr/bin/env bash
# ngf-bin and ngf-average on dumps from decks that are not ours (tests/lammps/foreign/), each checked
# against what the deck imposes or measures on its own, independently of ngf-tools:
#   couette-y  flat planes (fix wall/gran and wall/gran/region), the gradient along y, a load-controlled
#              top plane: ngf-bin --axis y --walls 0,GAP. The profile's sigma_zz equals -P and its
#              sigma_xz the top plane's shear force per area (both the planes' own contact forces,
#              wall/gran's per-atom output), the equilibrium check passes, and the velocity stays
#              between the two walls' velocities (flat walls slip: no more is known).
#   tall-box   grain walls of types 2 and 3 in a box three times as tall as the packing, so the
#              top wall lies below the box's mid-plane (the case that once gave a wrong wall
#              silently): ngf-bin --wall-types 2,3 puts the walls where the deck says they are, and
#              the profile's sigma_zz equals minus the flow's mean force on the wall per area (the
#              load, plus the damping of the wall's mean velocity as it still rises).
#   pour-flatwall  LAMMPS's examples/granular/in.pour.flatwall (lj units, a pour onto a flat floor):
#              the empty first frame skipped and counted, grains per frame, the grains' volume from the
#              layers, rho_s from the grains' mass, every label in lj units, a --timesteps selection.
#   pour-2d    LAMMPS's examples/pour/in.pour.2d (disks, dimension 2, gravity along -y, settled): found
#              2-D from the data and labelled so (N/m, kg/m^2); each layer's area fraction equal to the
#              disks' chords on its mid-line summed from the dump here; in the settled bulk, sigma_zz
#              equal to minus the weight per length of the disks above (their masses and g = 1 from the
#              dump and the deck); the same dump as 3-D (--dimension 3) refused with one line.
#   pour-drum  LAMMPS's examples/granular/in.pour.drum (lj units, a rotating drum half full, gravity across
#              its axis): ngf-bin --cylinder about the drum's axis refuses it in one line (not axisymmetric:
#              the heap leaves whole sectors of theta empty), and writes nothing.
# Usage: foreign.sh FOREIGN_DECK_DIR BUILD_DIR WORKDIR [couette-y|tall-box|pour-flatwall|pour-2d|pour-drum ...]
# (NGF_FOREIGN_REUSE=1 reuses a finished LAMMPS run in WORKDIR instead of running the deck again)
set -euo pipefail
fail() { echo "foreign $name: $*"; exit 1; }
# key=value of the deck's WALLS line: the log line "WALLS k1 v1 k2 v2 ..." (first pair: 0 GAP for couette)
walls() { awk -v k="$1" '$1 == "WALLS" {for (i = 2; i < NF; i += 2) if ($i == k) print $(i + 1)}' log.lammps | tail -1; }
meta() { awk -v k="$1" '$1 == "#" && $2 == k && $3 == "=" {print $4}' "$2"; }
# the named columns of a profile, by the names in its '#layer' header line (unit suffixes dropped)
cols() {
  awk -F'\t' -v cols="$1" 'BEGIN {n = split(cols, want, ",")}
    /^#layer/ {sub(/^#/, ""); for (i = 1; i <= NF; i++) {h = $i; sub(/\[.*/, "", h); idx[h] = i}; next}
    /^#/ {next}
    {for (k = 1; k <= n; k++) printf "%s%s", $(idx[want[k]]), (k < n ? "\t" : "\n")}' "$2"
}
# mean over the unflagged layers of a column, and its relative deviation from a reference
unflagged_mean() { cols "flags,$1" "$2" | awk '$1 == 0 {s += $2; n++} END {if (n) printf "%.6g\n", s / n}'; }
h5attr() { h5dump -a "/$2" "$1" | awk '/\(0\):/ {sub(/.*\(0\): */, ""); gsub(/"/, ""); print}'; }
within() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN {d = a / b - 1; exit !(d < r && d > -r)}'; }

# the whole run in a function, called on one line: bash reads a script as it runs it, so an edit of
# this file during a run would otherwise change what the rest of the run does
main() {
  decks=$(cd "$1" && pwd) build=$(cd "$2" && pwd) work=$3
  shift 3
  local cases=("$@")
  [ ${#cases[@]} -gt 0 ] || cases=(couette-y tall-box)
  mkdir -p "$work"
  work=$(cd "$work" && pwd)
  for name in "${cases[@]}"; do
    dir=$work/foreign-$name
    if [ "${NGF_FOREIGN_REUSE:-0}" = 1 ] && grep -q "^WALLS" "$dir/log.lammps" 2>/dev/null; then
      cd "$dir"  # a finished run of the same deck, kept (for work on the checks)
    else
      rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
      lmp -in "$decks/in.$name" -log log.lammps -screen none >/dev/null || { tail -5 log.lammps; fail "lmp failed"; }
    fi
    case $name in
    couette-y)
      gap=$(awk '$1 == "WALLS" {print $3}' log.lammps | tail -1)
      v_top=$(walls V_TOP) fx=$(walls TOP_FX_PER_A) fy=$(walls TOP_FY_PER_A) fxb=$(walls BOTTOM_FX_PER_A) fyb=$(walls BOTTOM_FY_PER_A)
      [ -n "$gap" ] && [ -n "$fx" ] || fail "no WALLS line in log.lammps"
      # the stresses the planes put on the packing, from their own contact forces (the piston's load P
      # differs from them by its damping while the packing still compacts); in a steady flow the two
      # planes' forces are equal and opposite: a deck that is not yet steady is no test
      p=$(awk -v t="$fy" -v b="$fyb" 'BEGIN {printf "%.6g", (b - t) / 2}')
      tau=$(awk -v t="$fx" -v b="$fxb" 'BEGIN {printf "%.6g", (t - b) / 2}')
      within "$fyb" "$(awk -v f="$fy" 'BEGIN {print -f}')" 0.02 && within "$fx" "$(awk -v f="$fxb" 'BEGIN {print -f}')" 0.1 ||
        fail "the planes' forces per area (bottom $fxb, $fyb; top $fx, $fy Pa) do not balance: the deck is not steady"
      "$build/ngf-bin" -q --axis y --walls "0,$gap" --rho-s 2000 dump.couette.txt.zst -o bins.h5
      [ "$(h5attr bins.h5 gradient_axis)" = y ] || fail "gradient_axis attribute is '$(h5attr bins.h5 gradient_axis)', not y"
      "$build/ngf-average" -q --gravity 0,0,0 --wall-pressure "$p" --min-strain 0 --check-equilibrium bins.h5 -o profile.tsv ||
        fail "equilibrium check failed (rc $?): $(sed -n '/equilibrium_pass/p' profile.tsv)"
      szz=$(unflagged_mean stress_zz profile.tsv) sxz=$(unflagged_mean stress_xz profile.tsv)
      within "$szz" "-$p" 0.03 || fail "bulk sigma_zz $szz Pa, the planes' -P = -$p Pa"
      within "$sxz" "$tau" 0.05 || fail "bulk sigma_xz $sxz Pa, the planes' shear force per area $tau Pa"
      cols flags,velocity_x profile.tsv | awk -v v="$v_top" '$1 == 0 && ($2 <= 0 || $2 >= v) {bad++} END {exit bad > 0}' ||
        fail "a bulk layer moves faster than the top plane or backwards"
      echo "foreign $name: sigma_zz $szz Pa (planes: -$p), sigma_xz $sxz Pa (planes: $tau), equilibrium passed"
      ;;
    tall-box)
      p=$(walls P_WALL_MEAN) v=$(walls V) ztop=$(walls ZTOP) zhi=$(walls BOXTOP)
      [ -n "$ztop" ] || fail "no WALLS line in log.lammps"
      awk -v z="$ztop" -v h="$zhi" 'BEGIN {exit !(z < 0.5 * h)}' || fail "the top wall ($ztop m) is not below the box's mid-plane ($zhi m): not the case tested"
      "$build/ngf-bin" -q --wall-types 2,3 --rho-s 2500 dump.tall.txt.zst -o bins.h5
      [ "$(h5attr bins.h5 bottom_wall_types)" = 2 ] && [ "$(h5attr bins.h5 top_wall_types)" = 3 ] ||
        fail "walls: bottom type $(h5attr bins.h5 bottom_wall_types), top $(h5attr bins.h5 top_wall_types); the deck's are 2 and 3"
      # the walls in the last frame: ngf-bin's wall_top_z = mean z - R of the top wall's grains and
      # wall_bottom_z = mean z + R of the bottom wall's, against the same means taken by LAMMPS
      last() { h5dump -m %.12g -y -w 0 -A 0 -d "/frames/$1" bins.h5 | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' '\n' | awk 'NF {z = $1} END {print z}'; }
      got=$(last wall_top_z) gotb=$(last wall_bottom_z)
      within "$got" "$(walls ZTOP_MEAN_Z_MINUS_R)" 1e-6 || fail "ngf-bin's top wall at $got m, the deck's at $(walls ZTOP_MEAN_Z_MINUS_R) m"
      within "$gotb" "$(walls ZBOTTOM_MEAN_Z_PLUS_R)" 1e-6 || fail "ngf-bin's bottom wall at $gotb m, the deck's at $(walls ZBOTTOM_MEAN_Z_PLUS_R) m"
      "$build/ngf-average" -q --gravity 0,0,0 --wall-pressure "$p" --min-strain 0 --check-equilibrium bins.h5 -o profile.tsv ||
        fail "equilibrium check failed (rc $?)"
      szz=$(unflagged_mean stress_zz profile.tsv)
      within "$szz" "-$p" 0.05 || fail "bulk sigma_zz $szz Pa, the wall's load -$p Pa"
      cols flags,velocity_x profile.tsv | awk -v v="$v" '$1 == 0 && ($2 <= 0 || $2 >= v) {bad++} END {exit bad > 0}' ||
        fail "a bulk layer moves faster than the top wall or backwards"
      echo "foreign $name: walls found at the deck's heights (bottom $gotb m, top $got m, below the box's mid-plane $zhi/2 m), sigma_zz $szz Pa (load -$p)"
      ;;
    pour-flatwall)
      # LAMMPS's own example: a pour (its first frame empty), lj units, a flat floor; checked against
      # what the deck printed at every dump (grains.txt: step, grains, their volume)
      [ -s grains.txt ] || fail "the deck wrote no grains.txt"
      "$build/ngf-bin" --units lj --walls 0,30 --dt 0.001 --weight slab dump.flatwall.txt.zst -o bins.h5 2> bin.err ||
        fail "ngf-bin refused the pour: $(cat bin.err)"
      empty=$(awk '!/^#/ && $2 == 0' grains.txt | wc -l)
      [ "$empty" -ge 1 ] || fail "the deck's first dumps were not empty: not the case tested"
      case $(h5attr bins.h5 frames_without_grains_skipped) in "$empty (timesteps 0 to "*) ;;
        *) fail "frames_without_grains_skipped '$(h5attr bins.h5 frames_without_grains_skipped)', the deck's empty dumps: $empty" ;; esac
      grep -q "$empty frames without grains skipped" bin.err || fail "the skipped frames were not said on stderr: $(cat bin.err)"
      h5col() { h5dump -m %.12g -y -w 0 -A 0 -d "$2" "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' '\n' | awk 'NF {print $1}'; }
      # the grains in each frame, the deck's count at its step (the pour adds 926 ... 3000)
      paste <(h5col bins.h5 /frames/timestep) <(h5col bins.h5 /frames/flow_grains) > frames.txt
      awk 'NR == FNR {n[$1] = $2; next} !/^#/ && $2 > 0 && n[$1] != $2 {bad++} END {exit bad > 0}' frames.txt grains.txt ||
        fail "grains per frame differ from the deck's (ngf-bin: $(tr '\n' ' ' < frames.txt))"
      [ "$(wc -l < frames.txt)" -eq "$(awk '!/^#/ && $2 > 0' grains.txt | wc -l)" ] || fail "frames binned: $(wc -l < frames.txt), the deck's non-empty dumps: $(awk '!/^#/ && $2 > 0' grains.txt | wc -l)"
      # the grains' volume in the last frame: sum of phi * area * layer width, slab weighting (exact)
      dz=$(h5attr bins.h5 layer_width_sigma)
      vol=$(h5dump -m %.12g -y -w 0 -A 0 -d /layers/packing_fraction bins.h5 | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' '\n' |
            awk -v n="$(h5attr bins.h5 n_layers)" -v dz="$dz" 'NF {v[NR] = $1; m = NR} END {for (k = m - n + 1; k <= m; k++) s += v[k]; printf "%.9g", s * 20 * 20 * dz}')
      want=$(awk '!/^#/ {v = $3} END {print v}' grains.txt)
      within "$vol" "$want" 1e-4 || fail "the grains' volume from the layers, $vol sigma^3, the deck's $want"
      # the solid density from the grains' mass and diameter (no SI default in lj units): the deck's dens 1
      within "$(h5attr bins.h5 rho_s_mass_per_sigma3)" 1 1e-5 || fail "rho_s $(h5attr bins.h5 rho_s_mass_per_sigma3), the deck's 1"
      # every label in lj units, none in SI
      "$build/ngf-average" -q --frames -5: --min-strain 0 bins.h5 -o profile.tsv
      grep -q '^# units = lj$' profile.tsv || fail "the profile does not say units = lj"
      if grep -E '^#' profile.tsv | grep -vE '^# (ngf-average|command:)' | grep -qE '\[(m|s|Pa|kg[^]]*|m/s[^]]*|1/s)\]|_(m|Pa|kg_per_m3|m_per_s2?|s) = '; then
        fail "an SI label in an lj profile: $(grep -E '^#' profile.tsv | grep -oE '\[(m|s|Pa)\]|[a-z_]+_(m|Pa|s) = ' | head -3 | tr '\n' ' ')"
      fi
      grep -q 'z\[sigma\]' profile.tsv && grep -q 'stress_zz\[epsilon/sigma^3\]' profile.tsv || fail "no z[sigma] or stress_zz[epsilon/sigma^3] column"
      # a selection by timestep: the frames from step 2000 on
      "$build/ngf-bin" -q --units lj --walls 0,30 --dt 0.001 --timesteps 2000: dump.flatwall.txt.zst -o sel.h5
      [ "$(h5col sel.h5 /frames/timestep | head -1)" = 2000 ] && [ "$(h5col sel.h5 /frames/timestep | wc -l)" -eq "$(awk '!/^#/ && $1 >= 2000' grains.txt | wc -l)" ] ||
        fail "--timesteps 2000: gave timesteps $(h5col sel.h5 /frames/timestep | tr '\n' ' ')"
      [ "$(h5attr sel.h5 frame_selection)" = "timesteps 2000:" ] || fail "frame_selection '$(h5attr sel.h5 frame_selection)'"
      echo "foreign $name: $empty empty frame skipped and said, grains per frame as the deck's ($(head -1 frames.txt | cut -f2) ... $(tail -1 frames.txt | cut -f2)), volume $vol sigma^3 (deck $want), rho_s 1, every label lj"
      ;;
    pour-drum)
      rc=0
      "$build/ngf-bin" -q --units lj --cylinder 15,15 dump.drum.txt -o shells.h5 2> bin.err || rc=$?
      [ $rc -eq 1 ] || fail "ngf-bin exit $rc on a drum's heap, not 1: $(cat bin.err)"
      [ "$(wc -l < bin.err)" -eq 1 ] && grep -q "dump.drum.txt:1: not axisymmetric about the axis (15, 15): the shell at r = .* grains in its emptiest eighth" bin.err ||
        fail "not the one-line refusal: $(cat bin.err)"
      [ ! -e shells.h5 ] || fail "a refused run left shells.h5"
      echo "foreign $name: refused: $(cat bin.err)"
      ;;
    pour-2d)
      # the settled pile: the last 6 frames (timesteps 35000-40000, kinetic energy < 1e-3 of its peak)
      "$build/ngf-bin" -q --axis y --walls 0,50 --dt 0.001 --timesteps 35000: dump.pour2d.txt.zst -o bins.tsv 2> bin.err ||
        fail "ngf-bin exit $?: $(cat bin.err)"
      [ "$(meta dimension bins.tsv)" = 2 ] || fail "dimension '$(meta dimension bins.tsv)' recorded, not 2"
      grep -q '^# rho_s_kg_per_m2 = ' bins.tsv && grep -q 'stress_contact_zz\[N/m\]' bins.tsv && ! grep -q '\[Pa\]' bins.tsv ||
        fail "a 2-D run's labels are not per length and per area"
      "$build/ngf-average" -q --gravity 0,-1,0 bins.tsv -o profile.tsv
      grep -q 'stress_zz\[N/m\]' profile.tsv && [ "$(meta dimension profile.tsv)" = 2 ] || fail "the profile lost the 2-D labels"
      w=$(meta layer_width_m bins.tsv)
      # from the dump alone, per layer k (mid-line y = (k + 1/2) w above the floor at y = 0), over the
      # same frames: the chords of the disks it cuts per length (the area fraction) and the weight per
      # length of the disks above it (sum of mass * g / Lx, g = 1 in the deck)
      zstdcat dump.pour2d.txt.zst | awk -v w="$w" '
        /ITEM: TIMESTEP/ {getline; ts = $1} /ITEM: ATOMS/ {on = ts >= 35000; nf += on; next} /ITEM/ {on = 0}
        on {for (k = 0; k < 30; k++) {y = (k + 0.5) * w; dy = $6 - y; if (dy * dy < $3 * $3) c[k] += 2 * sqrt($3 * $3 - dy * dy)
                                      if ($6 > y) m[k] += $4}}
        END {for (k = 0; k < 30; k++) printf "%d\t%.10g\t%.10g\n", k, c[k] / nf / 100, -m[k] / nf / 100}' > deck.tsv
      cols layer,packing_fraction,stress_zz profile.tsv | head -30 | paste - deck.tsv > both.tsv
      # the area fraction: the same chords, to rounding; the bulk (layers 2-6 d above the floor) as
      # measured outside the project (0.84-0.87)
      awk -F'\t' '$1 != $4 || ($5 > 0 ? ($2 / $5 - 1) : $2) > 1e-6 || ($5 > 0 ? ($2 / $5 - 1) : $2) < -1e-6 {bad++}
                  END {exit bad > 0}' both.tsv || fail "area fractions differ from the chords: $(head -5 both.tsv)"
      bulk=$(awk -F'\t' -v w="$w" '$1 * w >= 2 * 0.7527 && $1 * w <= 6 * 0.7527 {s += $2; n++} END {printf "%.4f", s / n}' both.tsv)
      awk -v b="$bulk" 'BEGIN {exit !(b > 0.83 && b < 0.88)}' || fail "bulk area fraction $bulk, not 0.84-0.87"
      # sigma_zz in the bulk against the weight above: the per-atom virial in 2-D over the strip's area.
      # The first two layers touch the floor, whose contacts (fix wall/gran) are not in the virial.
      err=$(awk -F'\t' '$1 >= 3 && $6 < -0.3 {r = $3 / $6 - 1; s += r * r; n++} END {printf "%.4f %d", sqrt(s / n), n}' both.tsv)
      awk -v e="${err% *}" -v n="${err#* }" 'BEGIN {exit !(n >= 6 && e < 0.06)}' ||
        fail "sigma_zz against the weight above: RMS relative deviation ${err% *} over ${err#* } layers (bound 0.06)"
      # told 3-D, the same dump is refused with one line
      rc=0; "$build/ngf-bin" --axis y --walls 0,50 --dt 0.001 --dimension 3 dump.pour2d.txt.zst -o bins3.h5 2> bin3.err || rc=$?
      [ $rc -eq 1 ] && grep -q "3-D asked for" bin3.err && [ "$(wc -l < bin3.err)" -le 2 ] && [ ! -e bins3.h5 ] ||
        fail "--dimension 3 on a 2-D dump: exit $rc, $(cat bin3.err)"
      echo "foreign $name: 2-D found and labelled; area fractions = the chords; bulk $bulk; sigma_zz = weight above within RMS ${err% *} (${err#* } layers); 3-D refused"
      ;;
    *) fail "unknown case" ;;
    esac
  done
}
main "$@"; exit $?
