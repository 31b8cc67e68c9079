#!/usr/bin/env bash
# Stage 2 of the accuracy study: our tools over the LAMMPS runs of runs.tsv, one table per knob, the
# accuracy-vs-cost plot and OUT/README.md. Usage: analyse.sh OUT BUILD
# Accuracy is measured against the best-resolved run of each series (ngf-accuracy -r); the yardstick
# laws are the fit of the 20 bundled small-scale profiles (data-samples/profiles-small).
# Costs: CPU seconds (user + sys) of lmp from each run's time.txt, of our tools from /usr/bin/time, of
# the PDE solver from its own timer (solve_seconds, median of 5).
set -euo pipefail
out=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
a=$out/analysis
t=$out/tables
mkdir -p "$a" "$t"
say() { echo "accuracy-study: $*" >&2; }

# ---- helpers
cpu() { awk '{for (i = 1; i < NF; i++) if ($(i + 1) == "s" && ($(i + 2) == "user," || $(i + 2) == "sys")) s += $i} END {printf "%.3f", s}' "$1"; }
# timed TIMEFILE CMD...: runs CMD, appends its CPU seconds to TIMEFILE
timed() { local f=$1; shift; /usr/bin/time -f "%U s user, %S s sys" -a -o "$f" "$@"; }
tool_cpu() { awk '{s += $1 + $4} END {printf "%.3f", s}' "$1"; }
# acc FILE QUANTITY COLUMN: one figure of an ngf-accuracy table
acc() {
  awk -v q="$2" -v c="$3" -f "$root/lammps-inputs/table.awk" -f <(printf %s '
    $1 == q {print $col[c]; found = 1}
    END {if (!found) print "NA"}') "$1"
}
# meta FILE KEY: a "key = value" line of a LAMMPS metadata file or a "# key = value" line of a table
meta() { awk -v k="$2" '{sub(/^# /, "")} $1 == k && $2 == "=" {print $3; exit}' "$1"; }
fmt() { awk -v x="$1" -v p="${2:-3}" 'BEGIN {if (x == "NA" || x == "") print "NA"; else printf "%.*g\n", p, x}'; }
# "shift ± se" with 2 digits
pm() { awk -v x="$1" -v e="$2" 'BEGIN {if (x == "NA") print "NA"; else printf "%+.3f ± %.3f", x, e}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }

# ---- the yardstick laws
params=$a/parameters.tsv
if [ ! -s "$params" ]; then
  "$build/ngf-fit" -q "$root"/data-samples/profiles-small/*.profile.tsv -o "$params"
fi

# ---- every run: layer data and profile (full window, default settings), with our tools' CPU time
runs=$(awk -F'\t' '!/^#/ && $1 != "id" && $3 != "kappa-highP" {print $1}' "$here/runs.tsv")  # kappa-highP: stiffness-highP.sh
for r in $runs; do
  d=$out/runs/$r
  [ -f "$d/.done" ] || { say "run $r missing (make -C studies/accuracy runs)"; exit 1; }
  flow=$(awk -F'\t' -v i="$r" '$1 == i {print $2}' "$here/runs.tsv")
  mkdir -p "$a/$r"
  if [ ! -s "$a/$r/profile.tsv" ]; then
    rm -f "$a/$r/tools.time"
    timed "$a/$r/tools.time" "$build/ngf-bin" -q --meta "$d/meta.$flow.txt" "$d/dump.$flow.txt.zst" -o "$a/$r/bins.h5"
    timed "$a/$r/tools.time" "$build/ngf-average" -q "$a/$r/bins.h5" -o "$a/$r/profile.tsv"
  fi
done
# the base runs write 1000 frames (for the frames series); beside the 200-frame runs they are charged
# the cost of 200 frames: the log's Output time of the sampled stage scaled to 200 frames
lammps_cpu() {
  local c
  c=$(cpu "$out/runs/$1/time.txt")
  case $1 in
    base-*) awk -v c="$c" '/^Loop time of/ {s += $4} /^Output  \|/ {o = $3} END {printf "%.2f", c * (1 - o / s * (1 - 200 / 1000))}' \
              "$out/runs/$1/log.lammps" ;;
    *) echo "$c" ;;
  esac
}

# ---- 1. frames: N and the interval (dense base runs: 1000 frames over the sampled window)
say "frames"
tf=$t/frames.tsv
printf "#flow\tselection\tframes\tinterval_steps\tlammps_cpu_s\ttools_cpu_s\tse_phi\tse_dv\tse_mu\tse_g\tN_eff_g\tbias_g\tbias_g_se\n" > "$tf"
for flow in planar-V1 gravity-P1-V1; do
  r=base-$flow
  d=$out/runs/$r
  f=$a/frames/$flow
  mkdir -p "$f"
  every=$(meta "$d/meta.$flow.txt" dump_interval_steps)
  total=$(meta "$d/meta.$flow.txt" frames)
  # the sampled stage: loop time and its output (dump) share, from the last timing breakdown of the log
  # (as fractions of all the run's loop time: the CPU time of time.txt is then split in those shares)
  read -r loop output < <(awk '/^Loop time of/ {l = $4; s += $4} /^Output  \|/ {o = $3} END {print l / s, o / s}' "$d/log.lammps")
  run_cpu=$(cpu "$d/time.txt")
  bin_cpu=$(awk '{print $1 + $4; exit}' "$a/$r/tools.time")  # the first line: ngf-bin over all frames
  ref=$f/stride-1.tsv
  # same window, every s-th frame; then the first N frames (shorter windows) at full density
  for sel in stride-1 stride-2 stride-5 stride-10 stride-20 stride-50 first-500 first-250 first-125 first-62; do
    case $sel in
      stride-*) s=${sel#stride-}; spec="::$s"; n=$(( (total + s - 1) / s )); window=1; interval=$((every * s)) ;;
      first-*) n=${sel#first-}; s=1; spec="0:$n"; window=$(awk -v n="$n" -v t="$total" 'BEGIN {print n / t}'); interval=$every ;;
    esac
    p=$f/$sel.tsv
    # the paper's strain criterion (25) scaled to the window, so that every selection keeps the
    # layers that reach strain 25 over the whole run
    ms=$(awk -v w="$window" 'BEGIN {print 25 * w}')
    [ -s "$p" ] || { : > "$f/$sel.time"; timed "$f/$sel.time" "$build/ngf-average" -q --min-strain "$ms" --frames "$spec" "$a/$r/bins.h5" -o "$p"; }
    # the naive error (every frame its own block) for N_eff = N (se_naive/se)^2
    [ -s "$f/$sel.naive.tsv" ] || "$build/ngf-average" -q --min-strain "$ms" --block-frames 1 --frames "$spec" "$a/$r/bins.h5" -o "$f/$sel.naive.tsv"
    "$build/ngf-accuracy" -r "$ref" "$p" -o "$f/$sel.acc.tsv"
    "$build/ngf-accuracy" "$f/$sel.naive.tsv" -o "$f/$sel.naive.acc.tsv"
    neff=$(awk -v n="$n" -v a="$(acc "$f/$sel.naive.acc.tsv" fluidity relative_se_median)" \
               -v b="$(acc "$f/$sel.acc.tsv" fluidity relative_se_median)" 'BEGIN {printf "%.1f", n * (a / b)^2}')
    # LAMMPS cost of this selection: the stages before sampling (paid whatever is sampled), the window's
    # share of the sampled stage's compute, and the dumps of its frames (the log's Output time)
    lc=$(awk -v c="$run_cpu" -v l="$loop" -v o="$output" -v w="$window" -v n="$n" -v t="$total" \
             'BEGIN {printf "%.1f", c * ((1 - l) + (l - o) * w + o * n / t)}')
    tc=$(awk -v b="$bin_cpu" -v n="$n" -v t="$total" -v a="$(tool_cpu "$f/$sel.time")" 'BEGIN {printf "%.3f", b * n / t + a}')
    printf "%s\t%s\t%d\t%d\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$flow" "$sel" "$n" "$interval" "$lc" "$tc" \
      "$(acc "$f/$sel.acc.tsv" packing_fraction relative_se_median)" "$(acc "$f/$sel.acc.tsv" velocity_fluctuation relative_se_median)" \
      "$(acc "$f/$sel.acc.tsv" friction_coefficient relative_se_median)" "$(acc "$f/$sel.acc.tsv" fluidity relative_se_median)" \
      "$neff" "$(acc "$f/$sel.acc.tsv" fluidity bias)" "$(acc "$f/$sel.acc.tsv" fluidity bias_se)" >> "$tf"
  done
done

# ---- 2. stiffness, 3. system size: law shifts against the best-resolved run of the series
say "stiffness and size"
series_table() {  # series_table NAME REFERENCE_RUN RUN...
  local name=$1 refrun=$2; shift 2
  local tt=$t/$name.tsv
  printf "#run\tflow\tvalue\tgrains\tlammps_cpu_s\tcost_ratio\tlayers\tshift_mu_law\tshift_mu_law_se\tshift_F_law\tshift_F_law_se\tbias_phi\tbias_phi_se\n" > "$tt"
  for r in "$@"; do
    local flow value base_cpu
    flow=$(awk -F'\t' -v i="$r" '$1 == i {print $2}' "$here/runs.tsv")
    base_cpu=$(lammps_cpu "base-$flow")  # cost relative to the small scale's defaults
    value=$(awk -F'\t' -v i="$r" '$1 == i {print $4}' "$here/runs.tsv")
    case $name:$r in height:base-* | width:base-*) value=1 ;; esac  # the small scale's own size
    local ref=$a/$refrun/profile.tsv
    "$build/ngf-accuracy" --params "$params" -r "$ref" "$a/$r/profile.tsv" -o "$a/$r/accuracy-$name.tsv"
    local c g
    c=$(lammps_cpu "$r")
    g=$(meta "$out/runs/$r/meta.$flow.txt" n_grains_flow)
    local f=$a/$r/accuracy-$name.tsv
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$r" "$flow" "$value" "$g" "$c" "$(ratio "$c" "$base_cpu")" \
      "$(acc "$f" mu_law layers)" "$(acc "$f" mu_law bias)" "$(acc "$f" mu_law bias_se)" \
      "$(acc "$f" F_law bias)" "$(acc "$f" F_law bias_se)" "$(acc "$f" packing_fraction bias)" "$(acc "$f" packing_fraction bias_se)" >> "$tt"
  done
}
for flow in planar-V1 gravity-P1-V1; do
  series_table "kappa-$flow" "kappa-2e5-$flow" "base-$flow" "kappa-3e4-$flow" "kappa-1e5-$flow" "kappa-2e5-$flow"
done
series_table height height-2-planar-V1 height-0.5-planar-V1 base-planar-V1 height-2-planar-V1
series_table width width-2-planar-V1 width-0.5-planar-V1 base-planar-V1 width-2-planar-V1

# ---- wall-exclusion margin (analysis only): shifts against the widest margin
say "wall exclusion"
te=$t/exclusion.tsv
printf "#flow\twall_exclusion_d\tlayers\tshift_mu_law\tshift_mu_law_se\tshift_F_law\tshift_F_law_se\n" > "$te"
for flow in planar-V1 gravity-P1-V1; do
  r=base-$flow
  mkdir -p "$a/exclusion/$flow"
  for m in 6 4 3 2; do
    p=$a/exclusion/$flow/x-$m.tsv
    [ -s "$p" ] || "$build/ngf-average" -q --wall-exclusion "$m" "$a/$r/bins.h5" -o "$p"
    "$build/ngf-accuracy" --params "$params" -r "$a/exclusion/$flow/x-6.tsv" "$p" -o "$p.acc"
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$flow" "$m" "$(acc "$p.acc" mu_law layers)" "$(acc "$p.acc" mu_law bias)" \
      "$(acc "$p.acc" mu_law bias_se)" "$(acc "$p.acc" F_law bias)" "$(acc "$p.acc" F_law bias_se)" >> "$te"
  done
done

# ---- layer width and weighting (analysis only): against 0.25 d, cross-section (the paper's weighting)
say "layer width"
tw=$t/layers.tsv
printf "#flow\tlayer_width_d\tweighting\ttools_cpu_s\tlayers\tse_phi\tbias_phi\trms_phi\tse_shear_rate\tbias_shear_rate\trms_shear_rate\trms_g\n" > "$tw"
for flow in gravity-P1-V1 planar-V1; do
  r=base-$flow
  d=$out/runs/$r
  w=$a/layers/$flow
  mkdir -p "$w"
  for width in 0.25 0.5 1 2; do
    for weight in cross-section slab; do
      p=$w/w-$width-$weight.tsv
      if [ ! -s "$p" ]; then
        : > "$p.time"
        timed "$p.time" "$build/ngf-bin" -q --layer-width "$width" --weight "$weight" --meta "$d/meta.$flow.txt" \
          "$d/dump.$flow.txt.zst" -o "$w/w-$width-$weight.h5"
        timed "$p.time" "$build/ngf-average" -q "$w/w-$width-$weight.h5" -o "$p"
        rm -f "$w/w-$width-$weight.h5"
      fi
    done
  done
  for width in 0.25 0.5 1 2; do
    for weight in cross-section slab; do
      p=$w/w-$width-$weight.tsv
      "$build/ngf-accuracy" -r "$w/w-0.25-cross-section.tsv" "$p" -o "$p.acc"
      printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$flow" "$width" "$weight" "$(tool_cpu "$p.time")" \
        "$(acc "$p.acc" packing_fraction layers)" "$(acc "$p.acc" packing_fraction relative_se_median)" \
        "$(acc "$p.acc" packing_fraction bias)" "$(acc "$p.acc" packing_fraction rms_difference)" \
        "$(acc "$p.acc" shear_rate relative_se_median)" "$(acc "$p.acc" shear_rate bias)" \
        "$(acc "$p.acc" shear_rate rms_difference)" "$(acc "$p.acc" fluidity rms_difference)" >> "$tw"
    done
  done
done

# ---- PDE grid and method: error of g_pde against Newton on the finest grid, time from the solver's timer
say "pde"
tp=$t/pde.tsv
pdeprof=$root/data-samples/profiles-small/chute-fv-60.profile.tsv
mkdir -p "$a/pde"
"$build/ngf-pde-solve" -q --params "$params" --refine 256 "$pdeprof" -o "$a/pde/reference.tsv"
printf "#method\trefine\tnodes\tsolve_s\titerations\trms_g\tmax_g\n" > "$tp"
for method in newton transient; do
  for k in 1 2 4 8 16 32 64; do
    p=$a/pde/$method-$k.tsv
    times=()
    for rep in 1 2 3 4 5; do
      "$build/ngf-pde-solve" -q --params "$params" --method "$method" --refine "$k" "$pdeprof" -o "$p"
      times+=("$(meta "$p" solve_seconds)")
    done
    med=$(printf "%s\n" "${times[@]}" | sort -g | sed -n 3p)
    "$build/ngf-accuracy" --fields fluidity_pde -r "$a/pde/reference.tsv" "$p" -o "$p.acc"
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$method" "$k" "$(grep -vc '^#' "$p")" "$med" "$(meta "$p" iterations)" \
      "$(acc "$p.acc" fluidity_pde rms_difference)" "$(acc "$p.acc" fluidity_pde max_difference)" >> "$tp"
  done
done

# ---- the plot: relative error in g against CPU seconds, every knob
say "plot"
pd=$a/plot
mkdir -p "$pd"
awk -F'\t' '!/^#/ && $2 ~ /^stride/ {print $5 + $6, $10, 0}' "$tf" | sort -g > "$pd/frames-stride.dat"
awk -F'\t' '!/^#/ && ($2 ~ /^first/ || $2 == "stride-1") {print $5 + $6, $10, 0}' "$tf" | sort -g > "$pd/frames-window.dat"
for s in kappa-planar-V1 kappa-gravity-P1-V1 height width; do
  # |shift| with its error bar, the lower end kept above zero for the log axis (reference rows left out)
  awk -F'\t' '!/^#/ && $10 != 0 {e = $10 < 0 ? -$10 : $10; lo = e - $11; if (lo < e / 10) lo = e / 10; print $5, e, lo, e + $11}' \
    "$t/$s.tsv" | sort -g > "$pd/$s.dat"
done
awk -F'\t' '!/^#/ && $3 == "cross-section" {print $4, $12, 0}' "$tw" | sort -g > "$pd/layers.dat"
awk -F'\t' '!/^#/ && $1 == "newton" {print $4, $6, 0}' "$tp" | sort -g > "$pd/pde-newton.dat"
awk -F'\t' '!/^#/ && $1 == "transient" {print $4, $6, 0}' "$tp" | sort -g > "$pd/pde-transient.dat"
cat > "$pd/accuracy-cost.gp" <<'EOF'
set terminal pngcairo size 1000,700 font ",11"
set output "accuracy-cost.png"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "cost, CPU seconds (LAMMPS for the run knobs, our tools for the analysis knobs)"
set ylabel "relative error in g (see the tables for each knob's definition)"
set key outside right
set grid
plot "frames-stride.dat" u 1:2 w lp pt 7 t "frames: interval (same window)", \
     "frames-window.dat" u 1:2 w lp pt 5 t "frames: window length", \
     "kappa-planar-V1.dat" u 1:2:3:4 w yerrorlines pt 9 t "stiffness (planar)", \
     "kappa-gravity-P1-V1.dat" u 1:2:3:4 w yerrorlines pt 11 t "stiffness (gravity)", \
     "height.dat" u 1:2:3:4 w yerrorlines pt 13 t "box height", \
     "width.dat" u 1:2:3:4 w yerrorlines pt 15 t "box width", \
     "layers.dat" u 1:2 w lp pt 4 t "layer width", \
     "pde-newton.dat" u 1:2 w lp pt 6 t "PDE grid, Newton", \
     "pde-transient.dat" u 1:2 w lp pt 8 t "PDE grid, transient"
EOF
(cd "$pd" && gnuplot accuracy-cost.gp) && cp "$pd/accuracy-cost.png" "$out/accuracy-cost.png"

say "stiffness where the pressure is high"
"$here/stiffness-highP.sh" "$out" "$build" > /dev/null

"$here/report.sh" "$out" > "$out/README.md.tmp" && mv "$out/README.md.tmp" "$out/README.md"
say "done: $out/README.md"
