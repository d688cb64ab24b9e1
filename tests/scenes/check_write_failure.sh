#!/usr/bin/env bash
# usage: check_write_failure.sh WORK LIMIT_KIB SCENE SCENE_FLAGS...
# A write that fails mid-run (a full disk, simulated with a file-size limit
# of LIMIT_KIB: the kernel then refuses the write with EFBIG) must end the run
# with exit 4 and one line naming the file, leave no temporary file, and keep
# what was written before valid (fluid.pvd lists only frames that exist).
set -u
work=$1; limit=$2; scene=$3; shift 3
rm -rf "$work" && mkdir -p "$work" || exit 1
bash -c 'ulimit -f "$0"; trap "" XFSZ; exec "$@"' "$limit" "$scene" "$@" --out "$work/out" >/dev/null 2>"$work/err"
code=$?
err=$(tr '\r' '\n' <"$work/err" | grep -v ' t = ')
if [[ $code -ne 4 ]]; then echo "FAIL: exit code $code, expected 4: $err"; exit 1; fi
if [[ $(grep -c . <<<"$err") -ne 1 ]]; then echo "FAIL: not one line: $err"; exit 1; fi
grep -q "error: writing '.*' failed: File too large" <<<"$err" || { echo "FAIL: the line does not name the write: $err"; exit 1; }
if compgen -G "$work/out/*.tmp-*" >/dev/null; then echo "FAIL: temporary files left: $(ls "$work/out")"; exit 1; fi
for frame in $(grep -o 'file="[^"]*"' "$work/out/fluid.pvd" | cut -d'"' -f2); do
  [[ -s "$work/out/$frame" ]] || { echo "FAIL: fluid.pvd lists $frame, which is missing"; exit 1; }
done
echo "ok: exit 4: $err"
