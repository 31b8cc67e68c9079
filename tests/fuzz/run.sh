#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan), seeds them from data-samples/ and runs each for
# FUZZ_SECONDS (default 600), both at once. Findings land in results/fuzz/<target>/ (crash-*, timeout-*);
# turn each into a regression test with its input under tests/data/. Usage: tests/fuzz/run.sh [SECONDS]
set -eu  # no pipefail: the seeding pipes end in head, which closes them early
here=$(cd "$(dirname "$0")/../.." && pwd)
secs=${1:-${FUZZ_SECONDS:-600}}
build=$here/build-fuzz
(cd "$here" && cmake --preset fuzz > /dev/null)
cmake --build "$build" -j 2 > /dev/null
out=$here/results/fuzz
mkdir -p "$out/dump/corpus" "$out/table/corpus"
# seeds: the head of each sample dump as text (first byte: mode), zstd- and gzip-compressed, and the
# tools' own TSV outputs
for f in "$here"/data-samples/*/dump.*.txt.zst; do
  n=$(basename "$f" .txt.zst)
  { printf '\002'; zstd -dc "$f" | head -c 60000; } > "$out/dump/corpus/$n.txt"
  { printf '\000'; zstd -dc "$f" | head -c 20000; } > "$out/dump/corpus/$n.nostress.txt"
  { printf '\002'; zstd -dc "$f" | head -c 60000 | zstd -q -c; } > "$out/dump/corpus/$n.zst"
  { printf '\002'; zstd -dc "$f" | head -c 60000 | gzip -c; } > "$out/dump/corpus/$n.gz"
done
for f in "$here"/data-samples/profiles-small/planar-V1.profile.tsv "$here"/data-samples/profiles-small/chute-fv-60.profile.tsv; do
  head -c 20000 "$f" > "$out/table/corpus/$(basename "$f")"
done
if [ -x "$here/build/ngf-bin" ]; then
  "$here/build/ngf-bin" -q --meta "$here/data-samples/planar-V1/meta.planar-V1.txt" \
    "$here/data-samples/planar-V1/dump.planar-V1.txt.zst" -o - | head -c 30000 > "$out/table/corpus/layers.tsv"
  "$here/build/ngf-fit" -q "$here"/data-samples/profiles-small/*.profile.tsv -o "$out/table/corpus/params.tsv" || true
fi
run() {  # target dir
  (cd "$out/$2" && "$build/tests/fuzz/$1" -max_total_time="$secs" -timeout=1 -rss_limit_mb=2048 \
     -print_final_stats=1 corpus > fuzz.log 2>&1; echo "$1: exit $?" >> fuzz.log)
}
run fuzz_dump_reader dump &
run fuzz_table_reader table &
wait
for t in dump table; do
  tail -12 "$out/$t/fuzz.log" | grep -E "stat::number_of_executed_units|exit|Done|ERROR|SUMMARY" || true
  ls "$out/$t" | grep -E '^(crash|timeout|oom|leak)-' || echo "$t: no findings"
done
