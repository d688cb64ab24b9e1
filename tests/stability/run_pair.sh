#!/usr/bin/env bash
# usage: run_pair.sh MODE COMPARE SCENE WORK TOLERANCE EXTRA -- SCENE_FLAGS...
# Runs SCENE twice into WORK/a and WORK/b and compares the outputs with
# COMPARE (compare_runs, TOLERANCE 0 = bit for bit). MODE:
#   resume     a: uninterrupted. b: stopped early with EXTRA (e.g.
#              "--checkpoint-every 0.05 --max-steps 300"), then continued
#              with --resume WORK/b. Passes when b resumed from a checkpoint
#              after step 0 and a and b agree.
#   repeat     the same flags twice. Passes when they agree.
#   threads    a: --threads 1, b: --threads 2. Passes when they agree.
#   perturbed  b adds EXTRA (another physics flag). Passes when compare_runs
#              finds a difference (exit 1): the comparison can fail.
set -u
mode=$1; compare=$2; scene=$3; work=$4; tolerance=$5; extra=$6; shift 6
[[ "${1:-}" == "--" ]] && shift
rm -rf "$work" && mkdir -p "$work" || exit 1
run() {  # run LOG ARGS...
  local log=$1; shift
  "$scene" "$@" >"$work/$log.log" 2>&1
  local code=$?
  if [[ $code -ne 0 ]]; then echo "FAIL: $scene $* exited with $code:"; tail -3 "$work/$log.log"; exit 1; fi
}
case "$mode" in
  resume)
    run a "$@" --out "$work/a"
    # shellcheck disable=SC2086
    run b-stopped "$@" $extra --out "$work/b"
    [[ -f "$work/b/checkpoint.bin" || -f "$work/b/checkpoint.json" ]] || { echo "FAIL: the stopped run wrote no checkpoint"; exit 1; }
    stopped=$(grep -o '"steps": [0-9]*' "$work/b/run.json" | grep -o '[0-9]*$')
    run b-resumed "$@" --resume "$work/b"
    resumed=$(grep -A3 '"resumed_from"' "$work/b/run.json" | grep -o '"step": [0-9]*' | grep -o '[0-9]*$')
    if [[ -z "$resumed" || "$resumed" -eq 0 || "$resumed" -ge "$stopped" ]]; then
      echo "FAIL: expected a resume from a checkpoint in (0, $stopped) steps, got '${resumed}'"; exit 1
    fi
    echo "stopped at step $stopped, resumed from the checkpoint at step $resumed"
    ;;
  repeat)
    run a "$@" --out "$work/a"
    run b "$@" --out "$work/b"
    ;;
  threads)
    run a "$@" --threads 1 --out "$work/a"
    run b "$@" --threads 2 --out "$work/b"
    ;;
  perturbed)
    run a "$@" --out "$work/a"
    # shellcheck disable=SC2086
    run b "$@" $extra --out "$work/b"
    "$compare" "$work/a" "$work/b" "$tolerance"
    code=$?
    if [[ $code -eq 1 ]]; then echo "ok: the comparison found the perturbation"; exit 0; fi
    echo "FAIL: compare_runs exited with $code, expected 1 (difference found)"; exit 1
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
"$compare" "$work/a" "$work/b" "$tolerance"
