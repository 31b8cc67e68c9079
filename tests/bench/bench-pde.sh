#!/usr/bin/env bash
# ngf-pde-solve's solver, Newton against time stepping to the same scaled residual (1e-10), 100 .. 10^5
# nodes: ngf_bench_pde in 3 processes x 3 repetitions (CPU time), median of the 9 per benchmark, as a
# table with the ratios. Several processes: on this VM a process's timings come out in one of two
# modes ~35 % apart (placement of the work arrays), which repetitions inside one process do not sample.
# Usage: bench-pde.sh BUILD_DIR
set -euo pipefail
b=$1/tests/bench/ngf_bench_pde
csv=$(mktemp)
trap 'rm -f "$csv"' EXIT
for p in 1 2 3; do
  "$b" --benchmark_repetitions=3 --benchmark_format=csv 2>/dev/null >> "$csv"
done
awk -F, '
  $1 == "name" {for (i = 1; i <= NF; i++) head[i] = $i; next}
  $1 ~ /^"run\// && $1 !~ /_(mean|median|stddev|cv)"$/ {
    name = $1; gsub(/"/, "", name)
    split(name, part, "/"); method = part[2]; nodes = part[3]
    k = ++count[method, nodes]
    t[method, nodes, k] = $4 * ($5 == "ms" ? 1 : $5 == "us" ? 1e-3 : 1e3)  # cpu_time in ms
    for (i = 1; i <= NF; i++) if (head[i] == "\"iterations\"") it[method, nodes] = $i
    if (!(nodes in seen)) {seen[nodes] = 1; order[++n] = nodes}  # listed in increasing order
  }
  function median(m, x,    c, i, j, v, tmp) {
    c = count[m, x]
    for (i = 1; i <= c; i++) v[i] = t[m, x, i]
    for (i = 2; i <= c; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) {tmp = v[j]; v[j] = v[j - 1]; v[j - 1] = tmp}
    return c % 2 ? v[(c + 1) / 2] : (v[c / 2] + v[c / 2 + 1]) / 2
  }
  END {
    print "| nodes | Newton | Newton, trimmed heap | transient, adaptive Δt | transient, fixed Δt | fixed Δt / Newton | adaptive / Newton |"
    print "|---|---|---|---|---|---|---|"
    for (k = 1; k <= n; k++) {
      m = order[k]
      nw = median("newton", m); ad = median("transient_adaptive_dt", m)
      has_fixed = ("transient_fixed_dt", m) in count
      fx = has_fixed ? median("transient_fixed_dt", m) : 0
      f = has_fixed ? sprintf("%.3g ms (%d steps)", fx, it["transient_fixed_dt", m]) : "—"
      r = has_fixed ? sprintf("%.0f×", fx / nw) : "—"
      printf "| %s | %.3g ms (%d it.) | %.3g ms | %.3g ms (%d steps) | %s | %s | %.1f× |\n", m, nw, it["newton", m],
        median("newton_trimmed_heap", m), ad, it["transient_adaptive_dt", m], f, r, ad / nw
    }
  }' "$csv"
