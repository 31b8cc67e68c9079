# Reading our TSV tables (a profile, ngf-fit's collapse data, ngf-accuracy's table) in awk, for the
# shell scripts of the chain, the status report and the accuracy study (part-goal.sh,
# scripts/long-status.sh, studies/accuracy/), which mawk runs: include it
# first, awk -f table.awk -f PROGRAM (a program in a string: -f <(printf %s "$prog")). It fills
#   meta[key]  the header's "# key = value" lines
#   col[name]  the column number of each name in the column header ("#name[unit]<TAB>...": the one line
#              whose "#" a name follows at once; comments and metadata have "# ")
# and skips every other comment line, so the program sees only the data rows. window_dv0() is a
# profile's sampling window in d/V0 (V0 = sqrt(6 P0/(pi rho_s)), P0 = kn/(kappa d), as in material.lmp);
# flagged(f, bit) reads a layer's flags with the bits of src/io/profile_format.hpp (FLAG_WALL,
# FLAG_STRAIN, FLAG_GRAINS); jackknife_se(th, m) is the delete-one jackknife's error.
BEGIN {FS = "\t"; FLAG_WALL = 1; FLAG_STRAIN = 2; FLAG_GRAINS = 4}
/^# [a-zA-Z0-9_]+ = / {
  k = $0; sub(/^# /, "", k); sub(/ = .*/, "", k)
  x = $0; sub(/^[^=]*= /, "", x); meta[k] = x; next
}
/^#[a-zA-Z_]/ {for (i = 1; i <= NF; i++) {n = $i; sub(/^#/, "", n); sub(/\[.*/, "", n); col[n] = i}; next}
/^#/ {next}
function window_dv0(   p0, v0) {
  p0 = meta["kn_N_per_m"] / (meta["kappa"] * meta["d_m"])
  v0 = sqrt(6 * p0 / (3.141592653589793 * meta["rho_s_kg_per_m3"]))
  return meta["averaged_window_s"] * v0 / meta["d_m"]
}
function flagged(f, bit) { return int(f / bit) % 2 == 1 }
# jackknife_se(th, m): the delete-one jackknife error of the m estimates th[1..m], each made with one block
# left out: sqrt((m - 1)/m sum (th_k - mean)^2) (0 with fewer than 2)
function jackknife_se(th, m,   j, t, s2) {
  if (m < 2) return 0
  for (j = 1; j <= m; j++) t += th[j]
  t /= m
  for (j = 1; j <= m; j++) s2 += (th[j] - t)^2
  return sqrt((m - 1) / m * s2)
}
