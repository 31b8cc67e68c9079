#!/usr/bin/env bash
# make install, tried (issue 27): the build installed into a temporary prefix has every tool, its manual
# page (with examples) and the decks; a tool runs from there on a bundled dump, and, when lmp is
# installed, a deck runs from share/ngf-tools/lammps-inputs (a planar-V1 ci run cut to a few hundred
# steps) and the installed ngf-bin reads its dump.
# Usage: install.sh SOURCE_DIR BUILD_DIR WORKDIR
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "install: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
for t in ngf-bin ngf-average ngf-fit ngf-pde-solve ngf-compare ngf-accuracy ngf-systematics; do
  [ -x "$prefix/bin/$t" ] || fail "no $prefix/bin/$t"
  page=$prefix/share/man/man1/$t.1
  [ -s "$page" ] || fail "no manual page $page"
  text=$(MANWIDTH=100 man -l "$page" 2> /dev/null)
  grep -q "^EXAMPLES" <<<"$text" || fail "$t.1 has no EXAMPLES section"
  grep -q -- "--help" <<<"$text" || fail "$t.1 does not list the options of $t --help"
  [ "$("$prefix/bin/$t" --version)" = "$("$build/$t" --version)" ] || fail "$t: the installed version differs"
done
echo "install: 7 tools and their manual pages in $prefix"
MANPATH=$prefix/share/man man -w ngf-fit > /dev/null || fail "man does not find ngf-fit under the prefix's MANPATH"
decks=$prefix/share/ngf-tools/lammps-inputs
for f in in.flow run-flow.sh flows.tsv scale-ci.lmp material.lmp; do [ -e "$decks/$f" ] || fail "no $decks/$f"; done
[ -x "$decks/run-flow.sh" ] || fail "run-flow.sh is not executable once installed"
# a tool from the prefix, on a bundled dump
sample=$src/data-samples/planar-V1
"$prefix/bin/ngf-bin" -q --meta "$sample/meta.planar-V1.txt" "$sample/dump.planar-V1.txt.zst" -o - |
  "$prefix/bin/ngf-average" -q - -o "$work/planar-V1.profile.tsv"
grep -q '^# flow = planar-V1$' "$work/planar-V1.profile.tsv" || fail "the installed ngf-bin | ngf-average made no profile"
echo "install: the installed ngf-bin | ngf-average made a profile of the bundled planar-V1 dump"
if command -v lmp > /dev/null; then
  "$decks/run-flow.sh" planar-V1 ci "$work/run" 1 -var steps_press 200 -var steps_steady_min 400 -var steps_steady_max 400 \
    -var steps_sample_min 400 -var steps_sample_max 400 -var frames 4 -var restart_every 0 > "$work/run.out" 2>&1 ||
    { tail -5 "$work/run.out"; fail "the installed deck did not run"; }
  "$prefix/bin/ngf-bin" -q --meta "$work/run/meta.planar-V1.txt" "$work/run/dump.planar-V1.txt.zst" -o "$work/run.bins.h5"
  echo "install: the installed deck ran (planar-V1, ci, cut short) and the installed ngf-bin read its dump"
elif [ "${CI:-}" = true ]; then
  fail "no lmp: the installed deck was not run, and CI may not skip"
fi
