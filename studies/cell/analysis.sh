# The analyses of the cell study (sourced by analyse.sh, which sets build, out, profiles, long_runs and
# variants): what
# its kept analyses depend on, with the tools and studies/systematics/variants.tsv (analyse.sh makes them
# again when any of these change; a change to how the tables are written does not).
# average OUTPUT OPTIONS PARTS...: ngf-average with the baseline's strain rule unless OPTIONS give one
# (status 3, a failed equilibrium check: the profile is written, ngf-fit leaves the flow out and says so)
average() {
  local o=$1 opts rc=0
  read -r -a opts <<<"$2"
  [[ " $2 " == *" --min-strain "* ]] || opts+=(--min-strain 25)
  "$build/ngf-average" -q --check-equilibrium "${opts[@]}" "${@:3}" -o "$o" 2> "${o%.profile.tsv}.log" || rc=$?
  [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat "${o%.profile.tsv}.log" >&2; exit 1; }
}
# headline NAME PROFILE FLOW [TOP LONG]: the 20 long profiles (LONG: their directory, the bundled ones by
# default) with PROFILE as FLOW's, fitted and compared, in TOP/NAME (TOP: OUT by default); the headline is
# TOP/headlines/NAME.headline.tsv
headline() {
  local name=$1 p=$2 flow=$3 top=${4:-$out} long=${5:-$profiles}
  local dir=$top/$name
  [ -f "$long/$flow.profile.tsv" ] || { echo "analyse.sh: $flow is not one of the 20 long flows" >&2; exit 1; }
  mkdir -p "$dir/profiles" "$top/headlines"
  cp "$long"/*.profile.tsv "$dir/profiles/"
  cp "$p" "$dir/profiles/$flow.profile.tsv"
  "$build/ngf-fit" -q "$dir/profiles"/*.profile.tsv -o "$dir/parameters.tsv" --report "$dir/fit-report.md"
  "$build/ngf-compare" -q --params "$dir/parameters.tsv" "$dir/profiles"/*.profile.tsv -o "$dir/summary.tsv" \
    --headline "$top/headlines/$name.headline.tsv" --label "$name"
}
# the long flows' profiles under each analysis variant (the other 19 of a variant's headline), once
variant_names=() variant_options=()
while IFS=$'\t' read -r -u 3 name options; do variant_names+=("$name") variant_options+=("$options"); done \
  3< <(grep -v '^#' "$variants")
variant_long() {  # K: the 20 long profiles under variant K in OUT/variants/NAME/long
  local dir=$out/variants/${variant_names[$1]}/long f
  [ ! -f "$dir/.complete" ] || return 0
  mkdir -p "$dir"
  for f in "$profiles"/*.profile.tsv; do
    f=$(basename "$f" .profile.tsv)
    average "$dir/$f.profile.tsv" "${variant_options[$1]}" "$long_runs/$f"/parts/part-*.bins.h5
  done
  touch "$dir/.complete"
}
# side K NAME DIR N FLOW: the headline of DIR's first N parts as NAME@N, analysed as the baseline (K empty:
# in OUT, with the bundled long profiles) or under variant K (in OUT/variants/VARIANT, with the long flows
# under it); kept when an earlier call made it (the committed parts of a chain do not change)
side() {
  local top=$out opts="" long=$profiles name=$2@$4
  if [ -n "$1" ]; then top=$out/variants/${variant_names[$1]} opts=${variant_options[$1]} long=$top/long; fi
  [ ! -f "$top/headlines/$name.headline.tsv" ] || return 0
  [ -z "$1" ] || variant_long "$1"
  mapfile -t ps < <(ls "$3"/parts/part-*.bins.h5 | head -n "$4")
  average "$top/$name.profile.tsv" "$opts" "${ps[@]}"
  headline "$name" "$top/$name.profile.tsv" "$5" "$top" "$long"
}
# jackknife NAME DIR N: DIR's first N parts averaged N times with part k left out, as OUT/NAME@N.jk/k.profile.tsv
# (the baseline's options; kept when an earlier call made them). A mean over layers takes its error from
# these (jk_means in analyse.sh): the layers' own errors are not independent, since neighbouring layers share
# the shear-rate stencil and the Phi smoothing and a creeping core moves as one.
jackknife() {
  local dir=$out/$1@$3.jk k
  [ ! -f "$dir/.complete" ] || return 0
  mkdir -p "$dir"
  mapfile -t ps < <(ls "$2"/parts/part-*.bins.h5 | head -n "$3")
  # (a part left out from the middle leaves a gap in the window: allowed here)
  for k in "${!ps[@]}"; do average "$dir/$((k + 1)).profile.tsv" "--allow-gaps" "${ps[@]:0:k}" "${ps[@]:k+1}"; done
  touch "$dir/.complete"
}
# jk_headlines NAME N FLOW: the headline of each of OUT/NAME@N.jk's profiles as FLOW's (part k left out, the
# other 19 long profiles as they are), OUT/NAME@N.jk/headlines/K.headline.tsv: a 20-flow number's jackknife
# over this one flow's parts, the noise of a shift between two headlines that differ in this flow alone
# (kept when an earlier call made them)
jk_headlines() {
  local dir=$out/$1@$2.jk f k
  [ ! -f "$dir/.headlines" ] || return 0
  for f in "$dir"/*.profile.tsv; do
    k=$(basename "$f" .profile.tsv)
    headline "$k" "$f" "$3" "$dir"
    rm -rf "${dir:?}/$k/profiles"  # (the copies of the 20 profiles: only the headline is read)
  done
  touch "$dir/.headlines"
}
