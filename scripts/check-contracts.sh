#!/usr/bin/env bash
# Fails where the code breaks one of the contracts of issue 17 (README, "Layout"); lists each breach as
# FILE:LINE: what, exit 1; exit 0 when there is none.
# - numbers are parsed in one place: no from_chars, fast_float, CLI11's lexical_cast, sto*, strto*, ato*
#   or scanf outside src/core/number.hpp (a number option is apps::add_number);
# - the library starts no shell: no std::system or popen in src/;
# - the library names no option: no string literal in src/ that spells a flag ("--name"); an error
#   names a core::Remedy and each tool's main turns it into its flags;
# - a profile column is named only by its format's owner (src/io/profile_format.cpp): no string literal
#   equal to a profile quantity's column name, or its "_se" column, anywhere else in src/ or apps/.
#   (io/layer_schema.cpp and io/pde_format.cpp own the layer data's and the PDE output's own columns; a
#   line that uses such a word in another sense says so with the comment "not a column".)
# - a metadata key is named only by its owner (src/io/metadata_keys.hpp): no string literal equal to a
#   key elsewhere in src/ ({"flow", "1"}, a table column of that name, and lines saying "not key" aside);
#   a parameter name only by src/io/parameters.hpp (io::param; the headline and PDE formats own theirs).
# - arithmetic on measured numbers lives in the tested library, not in the scripts: no awk arithmetic
#   (scripts/awk-arithmetic.pl: an operator between operands, += or -=, a numeric function) in the shell
#   and awk files under studies/, lammps-inputs/ and scripts/ beyond what scripts/arithmetic-allowed.tsv
#   lists for that file (FILE, lines, why: a LAMMPS variable from the run's parameters, CPU bookkeeping,
#   or not yet moved); a file with fewer such lines than listed is a stale entry, also a breach. (Shell
#   arithmetic, $(( )), is integer only: counting.) Chains' deck copies (*/deck/) are their runs' record.
# - each formula in one place: the steps per tau (sqrt(500 kappa)) and the stiffness's step scaling
#   (sqrt(kappa/1e4)) and V0 (sqrt(6 P0/(pi rho_s))) in src/core/material.hpp,
#   the dense end's Phi_s (0.63) as rheology::dense_end_phi, nowhere else in the scripts or src/.
#   scripts/check-contracts.sh [ROOT]     (ROOT holds src/ and apps/; default: the repository)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=${1:-$(cd "$here/.." && pwd)}
cd "$root"
[ -d src ] || { echo "no src/ under $root"; exit 1; }
bad=0
report() {  # reads FILE:LINE hits; the caller runs it in this shell (not in a pipe) so bad sticks
  local hit
  while IFS= read -r hit; do
    [ -n "$hit" ] || continue
    echo "$hit: $1"
    bad=1
  done
}
report "a number parsed outside core/number.hpp" < <(grep -rsn --include='*.[ch]pp' -E 'from_chars|fast_float|lexical_cast|std::sto(d|f|i|l|ld|ll|ul|ull) *\(|strto(d|f|l|ld|ll|ul|ull) *\(|[^_a-z]ato(f|i|l|ll) *\(|scanf *\(' src apps |
  grep -v '^src/core/number.hpp:' | cut -d: -f1,2 || true)
report "a shell started by the library (use core::run_program)" < <(grep -rsn --include='*.[ch]pp' -E 'std::system *\(|[^_a-z]popen *\(' src |
  cut -d: -f1,2 || true)
# string literals only (perl-base is in every Debian): a comment may name an option
report "an option named by the library (name a core::Remedy instead)" < <(find src -name '*.[ch]pp' -print0 | sort -z |
  xargs -0 -r perl -ne 'while (/"((?:[^"\\]|\\.)*)"/g) { if ($1 =~ /--[a-z]/) { print "$ARGV:$.\n"; last } } close ARGV if eof' || true)
owner=src/io/profile_format.cpp
if [ -f "$owner" ]; then
  names=$(sed -n '/^const std::array<QuantityInfo/,/^}};/p' "$owner" | grep -o '{"[a-z_]*"' | tr -d '{"' || true)
  [ -n "$names" ] || { echo "$owner: no quantity_info table found"; exit 1; }
  for n in $names; do
    report "profile column '$n' named outside its format ($owner)" < <(grep -rsn --include='*.[ch]pp' -E "\"${n}(_se)?\"" src apps |
      grep -v -e "^$owner:" -e '^src/io/layer_schema.cpp:' -e '^src/io/pde_format.cpp:' -e 'not a column' | cut -d: -f1,2 || true)
  done
fi
# the metadata keys have one owner (src/io/metadata_keys.hpp): no string literal equal to one of them
# elsewhere in src/, but for a table column of the same name ({"flow", "1"}) or a line that says "not key"
keys_owner=src/io/metadata_keys.hpp
if [ -f "$keys_owner" ]; then
  keys=$(grep -o '= "[A-Za-z0-9_]*";' "$keys_owner" | tr -d '=" ;' || true)
  [ -n "$keys" ] || { echo "$keys_owner: no keys found"; exit 1; }
  pattern=$(tr '\n' '|' <<<"$keys" | sed 's/|$//')
  report "a metadata key spelt outside its owner ($keys_owner: use io::key::)" < <(find src -name '*.[ch]pp' -print0 | sort -z |
    xargs -0 -r perl -ne 'BEGIN {$k = shift @ARGV} next if m{^\s*//} || /not key/; my $c = $_; $c =~ s{//.*}{};
      while ($c =~ /"((?:[^"\\]|\\.)*)"(\s*,\s*")?/g) { my ($w, $col) = ($1, $2); if (!$col && $w =~ /^(?:$k)$/) { print "$ARGV:$.\n"; last } } close ARGV if eof' "$pattern" |
    grep -v "^$keys_owner:" || true)
fi
# the parameter file's names have one owner (src/io/parameters.hpp, io::param): no string literal equal to
# one elsewhere in src/ but in the formats that own the same words for themselves (the headline's
# quantities, the PDE output's keys) or a line that says "not param"
params_owner=src/io/parameters.hpp
if [ -f "$params_owner" ]; then
  params=$(sed -n '/^namespace param {/,/^}/p' "$params_owner" | grep -o '= "[A-Za-z0-9_]*";' | tr -d '=" ;' || true)
  [ -n "$params" ] || { echo "$params_owner: no parameter names found"; exit 1; }
  pattern=$(tr '\n' '|' <<<"$params" | sed 's/|$//')
  report "a parameter name spelt outside its owner ($params_owner: use io::param::)" < <(find src -name '*.[ch]pp' -print0 | sort -z |
    xargs -0 -r perl -ne 'BEGIN {$k = shift @ARGV} next if m{^\s*//} || /not param/; my $c = $_; $c =~ s{//.*}{};
      while ($c =~ /"((?:[^"\\]|\\.)*)"/g) { my $w = $1; if ($w =~ /^(?:$k)$/) { print "$ARGV:$.\n"; last } } close ARGV if eof' "$pattern" |
    grep -v -e "^$params_owner:" -e '^src/io/headline_format.hpp:' -e '^src/io/pde_format.hpp:' || true)
fi
# arithmetic in the scripts' awk programs, against the allowed list (FILE<TAB>LINES<TAB>WHY)
allowed=scripts/arithmetic-allowed.tsv
declare -A allow=() allow_line=()
if [ -f "$allowed" ]; then
  k=0
  while IFS=$'\t' read -r f n _; do k=$((k + 1)); [[ -z $f || $f == \#* ]] || { allow[$f]=$n; allow_line[$f]=$k; }; done < "$allowed"
fi
mapfile -t script_files < <(find studies lammps-inputs scripts \( -name '*.sh' -o -name '*.awk' \) -not -path '*/deck/*' -not -path scripts/check-contracts.sh 2> /dev/null | sort)
declare -A found=() hits=()
if [ "${#script_files[@]}" -gt 0 ]; then
  while IFS=: read -r f l; do found[$f]=$(( ${found[$f]:-0} + 1 )); hits[$f]+="$f:$l "; done < <(perl "$here/awk-arithmetic.pl" "${script_files[@]}")
fi
for f in "${!found[@]}"; do
  if [ "${found[$f]}" -gt "${allow[$f]:-0}" ]; then
    for h in ${hits[$f]}; do echo "$h: arithmetic in an awk program (${found[$f]} such lines, $allowed allows ${allow[$f]:-0}): put it in the library"; done
    bad=1
  fi
done
for f in "${!allow[@]}"; do
  if [ "${found[$f]:-0}" -lt "${allow[$f]}" ]; then echo "$allowed:${allow_line[$f]}: $f has ${found[$f]:-0} lines of awk arithmetic, the list allows ${allow[$f]}: lower it"; bad=1; fi
done
# each formula in one place
formula() {  # PATTERN OWNER WHAT: code (comments and strings aside) matching PATTERN outside OWNER
  report "$3 outside its one place ($2)" < <(find studies lammps-inputs scripts src apps \( -name '*.sh' -o -name '*.awk' -o -name '*.[ch]pp' \) \
      -not -path '*/deck/*' -not -path scripts/check-contracts.sh -not -path "$2" -print0 2> /dev/null | sort -z |
    xargs -0 -r perl -ne 'BEGIN {$p = shift @ARGV} next if /another quantity/; my $c = $_; $c =~ s{//.*}{}; $c =~ s{^\s*#.*}{};
      $c =~ s/"(?:[^"\\]|\\.)*"/""/g; print "$ARGV:$.\n" if $c =~ /$p/; close ARGV if eof' "$1" || true)
}
formula 'sqrt\(500 ?\*' src/core/material.hpp "the steps per tau, sqrt(500 kappa),"
formula 'sqrt\([a-z_]+ ?/ ?1e4\)' src/core/material.hpp "the stiffness's step scaling, sqrt(kappa/1e4),"
formula 'sqrt\(6 ?\* ?[a-zA-Z_0-9]+ ?/ ?\(' src/core/material.hpp "V0 = sqrt(6 P0/(pi rho_s))"
formula '(^|[^0-9.])0\.63([^0-9]|$)' src/rheology/f_diagnostics.hpp "the dense end's Phi_s, 0.63 (rheology::dense_end_phi),"
[ "$bad" = 0 ] && echo "contracts: one number parser, no shell and no option names in the library, profile columns named by their owner, metadata keys and parameter names by theirs, no awk arithmetic beyond $allowed, each formula in one place"
exit "$bad"
