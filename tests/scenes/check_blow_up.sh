#!/usr/bin/env bash
# usage: check_blow_up.sh OUT_DIR COMMAND...
# Runs COMMAND --out OUT_DIR and passes when the run is stopped by the guard
# the way the README promises: exit code 3, a one-line diagnosis on stderr,
# and the output written so far intact: every frame fluid.pvd lists exists
# and is a complete VTK file, probes.csv holds finite numbers, run.json names
# the failure, and no temporary file is left behind.
out=$1; shift
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
err=$("$@" --out "$out" 2>&1 >/dev/null); code=$?
[[ $code -eq 3 ]] || fail "exit code $code, expected 3: $err"
diagnosis=$(grep -- "blow-up at step" <<<"$err")
[[ $(grep -c -- "blow-up at step" <<<"$err") -eq 1 ]] || fail "expected one diagnosis line: $err"
frames=$(grep -o 'file="[^"]*"' "$out/fluid.pvd" | cut -d'"' -f2)
[[ -n "$frames" ]] || fail "fluid.pvd lists no frame"
for f in $frames; do
  [[ -s "$out/$f" ]] || fail "frame $f listed in fluid.pvd is missing"
  tail -c 64 "$out/$f" | grep -q "</VTKFile>" || fail "frame $f is incomplete"
done
awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) bad = 1 }
         END { exit (NR < 2 || bad) }' "$out/probes.csv" || fail "probes.csv is empty or holds a non-finite value"
grep -q '"failure"' "$out/run.json" || fail "run.json does not record the failure"
if ls "$out" | grep -q '\.tmp-'; then fail "a temporary file was left behind"; fi
echo "ok: $diagnosis; $(wc -w <<<"$frames") frames intact"
