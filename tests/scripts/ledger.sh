#!/usr/bin/env bash
# scripts/ledger.sh on a made-up run root: a finished chain (.done, no checkpoint), a chain in its
# sampling stage (its latest checkpoint's state; a dot in its name, as in gravity-P1-V0.5), and two
# superseded runs' ledgers. Each row's legs and
# CPU hours, and the total counting the superseded run's CPU.
#   tests/scripts/ledger.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
fail() { echo "ledger: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work/a/parts" "$work/b-V0.5/chain" "$work/b-V0.5/parts" "$work/superseded"
head='#leg\tstarted_utc\thost\tnp\tstart_stage\tstart_part\tend_stage\tend_part\twall_s\tcpu_s\texit\n'
printf "$head"'leg-001\tt\tvm\t1\t1\t0\t5\t1\t4000\t3600\t143\nleg-002\tt\tvm\t1\t5\t1\t6\t2\t8000\t7200\t0\n' > "$work/a/ledger.tsv"
touch "$work/a/.done" "$work/a/parts/part-0001.bins.h5" "$work/a/parts/part-0002.bins.h5"
printf "$head"'leg-001\tt\tvm\t1\t1\t0\t5\t1\t2000\t1800\t143\n' > "$work/b-V0.5/ledger.tsv"
printf 'variable chain_stage equal 5\nvariable n_parts equal 4\n' > "$work/b-V0.5/chain/ckpt_000003.state.lmp"
touch "$work/b-V0.5/parts/part-0001.bins.h5"
printf "$head"'leg-001\tt\tvm\t1\t1\t0\t6\t3\t9000\t9000\t0\n' > "$work/superseded/a.arrested.ledger.tsv"
printf "$head"'leg-001\tt\tvm\t1\t1\t0\t6\t3\t1800\t1800\t0\n' > "$work/superseded/b-V0.5.short-span.ledger.tsv"
out=$("$src/scripts/ledger.sh" "$work")
for row in '| a | 2 | 3.00 | 3.33 | done | 2 of 2 |' '| b-V0.5 | 1 | 0.50 | 0.56 | sampling | 1 of 4 |' \
           '| a (superseded run: arrested) | 1 | 2.50 | 2.50 | superseded | - |' '| b-V0.5 (superseded run: short-span) | 1 | 0.50 | 0.50 | superseded | - |' '| **total** | | **6.50** | 6.89 | | |'; do
  grep -qxF "$row" <<<"$out" || fail "no row '$row' in:"$'\n'"$out"
done
# the incline study's ledger: a closed bracket, an open one, a steady run
inc=$work/incline && mkdir -p "$inc"
printf '#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n22\t500\t2\tstopped\t300\t1800\n22\t900\t5\tflowing\t300\t1800\n#h_stop\t22\t2\t5\t3.5\t1.5\n' > "$inc/hstop-22.tsv"
printf '#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n21\t900\t5\tundecided\t300\t900\n21\t1400\t0\tkilled\t0\t1800\n' > "$inc/hstop-21.tsv"
printf '#theta_deg\tn_grains\tH_d\ttau_run\tv1\tv2\tdrift\tcpu_s\tprofile\tchecks\n24\t2600\t19.5\t750\t0.1\t0.1\t0\t3600\tp\tpassed\n22\t2200\t0\t0\t0\t0\t0\t1800\t-\tkilled\n' > "$inc/steady.tsv"
# a variant bracket (data/variants), a steady chain's row in steady.tsv (counted from its ledger, not twice)
# and that chain's ledger, and a chain still running (an orphaned leg stop.sh recorded among its legs)
mkdir -p "$inc/variants" "$work/chains/incline-23-2000/parts" "$work/chains/incline-21-3000/parts"
printf '#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n23\t4000\t6\tflowing\t300\t3600\n' > "$inc/variants/hstop-23-box20.tsv"
printf '23\t2000\t15\t750\t0.2\t0.2\t0\t900\tq\tpassed\tdata-samples/incline/chains/incline-23-2000\n' >> "$inc/steady.tsv"
printf "$head"'leg-001\tt\tvm\t1\t4\t0\t4\t0\t500\t450\t0\nleg-002\tt\tvm\t1\t5\t0\t6\t1\t500\t450\t0\n' > "$work/chains/incline-23-2000/ledger.tsv"
touch "$work/chains/incline-23-2000/.done" "$work/chains/incline-23-2000/parts/part-0001.bins.h5"
printf "$head"'leg-001\tt\tvm\t1\t4\t0\t4\t0\t500\t900\t0\norphan-77\tt\tvm\t1\t0\t0\t0\t0\t0\t900\tkilled\n' > "$work/chains/incline-21-3000/ledger.tsv"
out=$(CHAINS=$work/chains "$src/studies/incline/ledger.sh" "$inc")
for row in '| h_stop bracket at 21 degrees (open) | 2 tests | 0.75 |' '| h_stop bracket at 22 degrees (closed) | 2 tests | 1.00 |' \
           '| h_stop bracket at 23 degrees, box20 (open) | 1 tests | 1.00 |' \
           '| steady flow incline-23-2000, a chain (done; 1 sampled parts) | 2 legs | 0.25 |' \
           '| steady flow incline-21-3000, a chain (running or stopped; 0 sampled parts) | 2 legs | 0.50 |' \
           '| steady flow, 24 degrees, 2600 grains (H = 19.5 d) | 1 | 1.00 |' '| **total** | | **5.00** |' \
           '| steady flow, 22 degrees, 2200 grains (cut off by a session'"'"'s end: stop.sh) | 1 | 0.50 |'; do
  grep -qxF "$row" <<<"$out" || fail "no row '$row' in:"$'\n'"$out"
done
echo "ledger: rows and total pass (the long chains' and the incline study's)"
