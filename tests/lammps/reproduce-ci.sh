#!/usr/bin/env bash
# ctest lammps.reproduce-ci: the Makefile route from LAMMPS to the report, `make reproduce SCALE=ci`, in a
# run directory of its own: the 20 ci flows (our decks, stock lmp), ngf-bin, ngf-average, ngf-fit (the
# ci flows are short: their mu(I) form is degenerate and its linear limit is fitted, said in the
# report), ngf-pde-solve and ngf-compare; ~5 min of LAMMPS at -j2 here.
#   tests/lammps/reproduce-ci.sh ROOT BUILD RUN
set -euo pipefail
root=$1 build=$2 run=$3
rm -rf "$run"
make -C "$root" -j2 reproduce SCALE=ci BUILD="$build" RUN="$run" > "$run.log" 2>&1 || { tail -30 "$run.log"; exit 1; }
for f in compare/report.md compare/summary.tsv fit/parameters.tsv fit/report.md; do
  [ -s "$run/$f" ] || { echo "reproduce-ci: no $run/$f"; exit 1; }
done
n=$(ls "$run"/*/profile.tsv | wc -l)
[ "$n" = 20 ] || { echo "reproduce-ci: $n profiles, not 20"; exit 1; }
grep -q '^# mu_form = linear' "$run/fit/parameters.tsv" || grep -q '^# mu_form = mu_s + delta_mu' "$run/fit/parameters.tsv" ||
  { echo "reproduce-ci: no mu_form in the parameter file"; exit 1; }
echo "reproduce-ci: 20 flows from LAMMPS to $run/compare/report.md"
