#!/usr/bin/env bash
# usage: check_plots.sh WORK "PNG ..." SCENE SCENE_FLAGS...
# A finished run writes each named PNG into <out>/plots/ (tools/plot_run.py,
# against the scene's reference data), says where on stdout, and --no-plots
# writes none.
set -u
work=$1; pngs=$2; scene=$3; shift 3
rm -rf "$work" && mkdir -p "$work" || exit 1
out=$("$scene" "$@" --out "$work/run" 2>"$work/err") || { echo "FAIL: the run failed: $(tail -2 "$work/err")"; exit 1; }
grep -q "plots against the reference in $work/run/plots" <<<"$out" || {
  echo "FAIL: no line naming the plots: $(tail -3 "$work/err")"; exit 1; }
for png in $pngs; do
  file="$work/run/plots/$png"
  [[ -s "$file" ]] || { echo "FAIL: $png was not written"; exit 1; }
  [[ "$(head -c 8 "$file" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] || { echo "FAIL: $png is not a PNG"; exit 1; }
  (( $(stat -c %s "$file") > 20000 )) || { echo "FAIL: $png is too small to hold a plot"; exit 1; }
done
"$scene" "$@" --out "$work/bare" --no-plots >/dev/null 2>&1 || { echo "FAIL: the --no-plots run failed"; exit 1; }
[[ ! -e "$work/bare/plots" ]] || { echo "FAIL: --no-plots wrote plots"; exit 1; }
echo "ok: $pngs in $work/run/plots"
