#!/usr/bin/env bash
# usage: check_interrupt.sh COMPARE SCENE WORK SIGNAL EXPECTED_CODE TOLERANCE -- SCENE_FLAGS...
# A run stopped by SIGNAL (INT or TERM) must finish its step, exit with
# EXPECTED_CODE (128 + the signal) and one line naming the signal, leave a
# checkpoint and a run.json marked "interrupted" and no temporary file; and
# --resume must then give what an uninterrupted run gives, bit for bit
# (COMPARE: compare_runs; TOLERANCE 0 = bit for bit, a small one where Bullet
# bodies are in contact).
set -u
compare=$1; scene=$2; work=$3; signal=$4; expected=$5; tolerance=$6; shift 6
[[ "${1:-}" == "--" ]] && shift
rm -rf "$work" && mkdir -p "$work" || exit 1
"$scene" "$@" --out "$work/a" >"$work/a.log" 2>&1 || { echo "FAIL: the uninterrupted run failed"; exit 1; }

"$scene" "$@" --out "$work/b" >"$work/b.log" 2>"$work/b.err" &
pid=$!
for _ in $(seq 1 600); do  # until the third frame is written (60 s at most)
  [[ -f "$work/b/fluid_000002.vtp" ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -s "$signal" "$pid" 2>/dev/null || { echo "FAIL: the run ended before the signal"; exit 1; }
wait "$pid"; code=$?
err=$(cat "$work/b.err")
if [[ $code -ne $expected ]]; then echo "FAIL: exit code $code, expected $expected: $err"; exit 1; fi
grep -q "stopped by SIG$signal at step" "$work/b.err" || { echo "FAIL: no 'stopped by SIG$signal' line: $err"; exit 1; }
[[ -f "$work/b/checkpoint.bin" ]] || { echo "FAIL: no checkpoint after the signal"; exit 1; }
grep -q '"interrupted"' "$work/b/run.json" || { echo "FAIL: run.json is not marked interrupted"; exit 1; }
if compgen -G "$work/b/*.tmp-*" >/dev/null; then echo "FAIL: temporary files left: $(ls "$work/b")"; exit 1; fi
stopped=$(grep -o '"steps": [0-9]*' "$work/b/run.json" | grep -o '[0-9]*$')

"$scene" "$@" --resume "$work/b" >"$work/b-resumed.log" 2>&1 || {
  echo "FAIL: --resume after the signal failed:"; tail -3 "$work/b-resumed.log"; exit 1; }
"$compare" "$work/a" "$work/b" "$tolerance" || { echo "FAIL: the resumed run differs from the uninterrupted one"; exit 1; }
echo "ok: SIG$signal at step $stopped, exit $code, resumed to the same result: $(grep 'stopped by' "$work/b.err")"
