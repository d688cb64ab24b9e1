#!/usr/bin/env bash
# usage: check_resume_ranks.sh WORK MPIEXEC SCENE [flags]
# A checkpoint written on 2 ranks resumes only on 2: on 3 ranks, and on one
# process, the run stops with one line naming the count and exit code 2.
work=$1; mpiexec=$2; scene=$3; shift 3
rm -rf "$work" && mkdir -p "$work" || exit 1
"$mpiexec" --quiet --oversubscribe -np 2 "$scene" "$@" --checkpoint-every 0.05 --max-steps 600 --out "$work/run" \
  >"$work/write.log" 2>&1 || { echo "FAIL: the 2-rank run failed"; tail -3 "$work/write.log"; exit 1; }
[[ -f "$work/run/checkpoint.json" && -f "$work/run/checkpoint_1.bin" ]] || { echo "FAIL: no 2-rank checkpoint"; exit 1; }
check() {  # check LABEL COMMAND...
  local label=$1; shift
  err=$("$@" 2>&1 >/dev/null); code=$?
  [[ $code -eq 2 ]] || { echo "FAIL: $label: exit code $code, expected 2: $err"; exit 1; }
  line=$(grep -F -- "the checkpoint was written on 2 ranks: resume it on 2" <<<"$err")
  [[ $(wc -l <<<"$line") -eq 1 && -n "$line" ]] || { echo "FAIL: $label: expected one line: $err"; exit 1; }
  echo "ok: $label: $line"
}
check "3 ranks" "$mpiexec" --quiet --oversubscribe -np 3 "$scene" "$@" --resume "$work/run"
check "1 process" "$scene" "$@" --resume "$work/run"
