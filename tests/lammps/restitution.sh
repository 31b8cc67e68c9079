#!/usr/bin/env bash
# Two-grain head-on collision with the decks' material (lammps-inputs/material.lmp) at the decks' dt:
# the normal restitution coefficient, averaged over 20 impact phases within one time step, must be
# 0.1 within 2 %. Usage: restitution.sh LAMMPS_INPUTS_DIR
set -euo pipefail
deck=$1/in.restitution
sum=0 n=0
for p in $(seq 0 0.05 0.951); do
  e=$(lmp -in "$deck" -var deckdir "$1" -var phase "$p" -log none 2>/dev/null | awk '/^RESTITUTION/ {print $2}')
  [ -n "$e" ] || { echo "no RESTITUTION line from lmp (phase $p)"; exit 1; }
  sum=$(awk -v s="$sum" -v e="$e" 'BEGIN {print s + e}')
  n=$((n + 1))
done
mean=$(awk -v s="$sum" -v n="$n" 'BEGIN {printf "%.5f", s / n}')
echo "phase-averaged restitution e = $mean over $n impacts (target 0.1 +- 2 %)"
awk -v e="$mean" 'BEGIN {exit !(e > 0.098 && e < 0.102)}'
