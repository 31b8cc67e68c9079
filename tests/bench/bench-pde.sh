#!/usr/bin/env bash
# ngf-pde-solve's solver, Newton against time stepping to the same scaled residual (1e-10), 100 .. 10^5
# nodes: medians of 5 repetitions of ngf_bench_pde (CPU time), as a table with the ratios. Usage: bench-pde.sh BUILD_DIR
set -euo pipefail
b=$1/tests/bench/ngf_bench_pde
csv=$(mktemp)
trap 'rm -f "$csv"' EXIT
"$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null > "$csv"
awk -F, '
  $1 ~ /_median"$/ {
    name = $1; gsub(/"/, "", name); sub(/_median$/, "", name)
    split(name, part, "/"); method = part[2]; nodes = part[3]
    t[method, nodes] = $4 * ($5 == "ms" ? 1 : $5 == "us" ? 1e-3 : 1e3)  # cpu_time in ms
    for (i = 1; i <= NF; i++) if (head[i] == "\"iterations\"") it[method, nodes] = $i
    if (!(nodes in seen)) {seen[nodes] = 1; order[++n] = nodes}  # listed in increasing order
  }
  NR == 1 || $1 == "name" {for (i = 1; i <= NF; i++) head[i] = $i}
  END {
    print "| nodes | Newton | Newton, trimmed heap | transient, adaptive Δt | transient, fixed Δt | fixed Δt / Newton | adaptive / Newton |"
    print "|---|---|---|---|---|---|---|"
    for (k = 1; k <= n; k++) {
      m = order[k]
      f = (("transient_fixed_dt", m) in t) ? sprintf("%.3g ms (%d steps)", t["transient_fixed_dt", m], it["transient_fixed_dt", m]) : "—"
      r = (("transient_fixed_dt", m) in t) ? sprintf("%.0f×", t["transient_fixed_dt", m] / t["newton", m]) : "—"
      printf "| %s | %.3g ms (%d it.) | %.3g ms | %.3g ms (%d steps) | %s | %s | %.1f× |\n", m, t["newton", m], it["newton", m],
        t["newton_trimmed_heap", m], t["transient_adaptive_dt", m], it["transient_adaptive_dt", m], f, r,
        t["transient_adaptive_dt", m] / t["newton", m]
    }
  }' "$csv"
