#!/usr/bin/env bash
# a made-up study script that computes (each line below breaks a contract; it's never run)
m=$(awk -F'\t' '{s += $2} END {print s / NR}' data.tsv)
n=$(awk -v k=2e5 'BEGIN {printf "%d", sqrt(500 * k)}')
