# Reading our TSV tables (a profile, ngf-fit's collapse data) in awk, for the tests' own checks (a second,
# independent reading of what a tool wrote), which mawk runs; no study or deck reads tables with it (their
# numbers are the tools', ngf-study's). Include it
# first, awk -f table.awk -f PROGRAM (a program in a string: -f <(printf %s "$prog")). It fills
#   meta[key]  the header's "# key = value" lines
#   col[name]  the column number of each name in the column header ("#name[unit]<TAB>...": the one line
#              whose "#" a name follows at once; comments and metadata have "# ")
# and skips every other comment line, so the program sees only the data rows. flagged(f, bit) reads a
# layer's flags with the bits of src/io/profile_format.hpp (FLAG_WALL, FLAG_STRAIN, FLAG_GRAINS).
BEGIN {FS = "\t"; FLAG_WALL = 1; FLAG_STRAIN = 2; FLAG_GRAINS = 4}
/^# [a-zA-Z0-9_]+ = / {
  k = $0; sub(/^# /, "", k); sub(/ = .*/, "", k)
  x = $0; sub(/^[^=]*= /, "", x); meta[k] = x; next
}
/^#[a-zA-Z_]/ {for (i = 1; i <= NF; i++) {n = $i; sub(/^#/, "", n); sub(/\[.*/, "", n); col[n] = i}; next}
/^#/ {next}
function flagged(f, bit) { return int(f / bit) % 2 == 1 }
