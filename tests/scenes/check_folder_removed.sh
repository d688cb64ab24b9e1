#!/usr/bin/env bash
# usage: check_folder_removed.sh WORK SCENE SCENE_FLAGS...
# The output folder removed while the run writes into it (a disk unmounted, a
# user's rm): the run ends with exit 4 and one line naming the file it could
# not write, not a crash or a stream of VTK errors.
set -u
work=$1; scene=$2; shift 2
rm -rf "$work" && mkdir -p "$work" || exit 1
"$scene" "$@" --out "$work/out" >/dev/null 2>"$work/err" &
pid=$!
for _ in $(seq 1 600); do
  [[ -f "$work/out/fluid_000002.vtp" ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
rm -rf "$work/out"
wait "$pid"; code=$?
err=$(tr '\r' '\n' <"$work/err" | grep -v ' t = ')
if [[ $code -ne 4 ]]; then echo "FAIL: exit code $code, expected 4: $err"; exit 1; fi
if [[ $(grep -c . <<<"$err") -ne 1 ]]; then echo "FAIL: not one line: $err"; exit 1; fi
grep -q "error: .*'$work/out/.*': No such file or directory" <<<"$err" || { echo "FAIL: the line does not name the file: $err"; exit 1; }
echo "ok: exit 4: $err"
