#!/usr/bin/env bash
# Fails on an include that runs up the library's layers (README, "Layout"): a file in a folder of
# src/ (or in apps/) may include only its own folder and the folders of lower layers:
#   core < stats < io < dump < analysis < binning < averaging, rheology < pde, study < tools < apps
# (averaging and rheology are side by side, and pde and study: neither includes the other). Lists every violation as
# FILE:LINE: FOLDER includes HIGHER, exit 1; exit 0 when there are none.
#   scripts/check-layering.sh [ROOT]     (ROOT holds src/ and apps/; default: the repository)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
declare -A rank=([core]=0 [stats]=1 [io]=2 [dump]=3 [analysis]=4 [binning]=5 [averaging]=6 [rheology]=6 [pde]=7
                 [study]=7 [tools]=8 [apps]=9)
bad=0 files=0
while IFS= read -r f; do
  files=$((files + 1))
  rel=${f#"$root"/}
  case $rel in apps/*) dir=apps ;; src/*) dir=${rel#src/}; dir=${dir%%/*} ;; *) continue ;; esac
  [ -n "${rank[$dir]+x}" ] || { echo "$rel: folder '$dir' has no layer in scripts/check-layering.sh"; bad=1; continue; }
  while IFS=: read -r line dep; do
    [ "$dep" = "$dir" ] && continue
    [ -n "${rank[$dep]+x}" ] || continue  # not one of ours (a system or third-party header)
    if [ "${rank[$dep]}" -ge "${rank[$dir]}" ]; then
      echo "$rel:$line: $dir includes $dep (a higher or parallel layer)"
      bad=1
    fi
  done < <(grep -n '^#include "[a-z_]*/' "$f" | sed 's|^\([0-9]*\):#include "\([a-z_]*\)/.*|\1:\2|')
done < <(find "$root/src" "$root/apps" -name '*.hpp' -o -name '*.cpp' 2> /dev/null | sort)
[ "$files" -gt 0 ] || { echo "no sources under $root/src or $root/apps"; exit 1; }
[ "$bad" = 0 ] && echo "layering: $files files, no include runs up the layers"
exit "$bad"
