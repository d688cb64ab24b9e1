#!/usr/bin/env bash
# usage: check_out_in_use.sh WORK SCENE SCENE_FLAGS...
# A second run into an --out that holds a run is refused (exit 2, one line
# naming --out and --overwrite) and changes nothing there; with --overwrite it
# replaces that run: none of the first run's frames is left beside the new
# fluid.pvd, and files that are not a run's stay.
set -u
work=$1; scene=$2; shift 2
rm -rf "$work" && mkdir -p "$work/out" || exit 1
echo "notes" >"$work/out/my-notes.txt"
"$scene" "$@" --fps 400 --out "$work/out" >/dev/null 2>&1 || { echo "FAIL: the first run failed"; exit 1; }
first=$(ls "$work/out" | grep -c '^fluid_.*\.vtp$')
err=$("$scene" "$@" --fps 100 --out "$work/out" 2>&1 >/dev/null); code=$?
if [[ $code -ne 2 ]]; then echo "FAIL: exit code $code, expected 2: $err"; exit 1; fi
grep -q -- "--out: .* holds another run.*--overwrite" <<<"$err" || { echo "FAIL: the line does not say why: $err"; exit 1; }
[[ $(ls "$work/out" | grep -c '^fluid_.*\.vtp$') -eq $first ]] || { echo "FAIL: the refused run changed the folder"; exit 1; }
"$scene" "$@" --fps 100 --out "$work/out" --overwrite >/dev/null 2>&1 || { echo "FAIL: --overwrite failed"; exit 1; }
second=$(ls "$work/out" | grep -c '^fluid_.*\.vtp$')
listed=$(grep -c 'file="fluid_' "$work/out/fluid.pvd")
if [[ $second -ne $listed || $second -ge $first ]]; then
  echo "FAIL: $second frames in the folder, $listed in fluid.pvd, $first in the first run"; exit 1
fi
[[ -f "$work/out/my-notes.txt" ]] || { echo "FAIL: --overwrite removed a file that is not a run's"; exit 1; }
echo "ok: refused with exit 2 ($err); --overwrite left $second frames, all in fluid.pvd (the first run wrote $first)"
