#!/usr/bin/env bash
# usage: check_rank_failure.sh OUT_DIR COMMAND...
# A failure met by one rank only: rank 1 cannot write its piece of frame 3
# (a folder stands where the file goes). Passes when the run ends, every
# rank with it (no hang: ctest's timeout), with exit code 4 and one line that
# names rank 1.
out=$1; shift
rm -rf "$out" && mkdir -p "$out/fluid_000003_1.vtp" && touch "$out/fluid_000003_1.vtp/in-the-way"
err=$("$@" --out "$out" 2>&1 >/dev/null); code=$?
if [[ $code -ne 4 ]]; then echo "exit code $code, expected 4: $err"; exit 1; fi
if [[ $(grep -c -- "error: rank 1: " <<<"$err") -ne 1 ]]; then echo "expected one line naming rank 1: $err"; exit 1; fi
echo "ok: exit $code: $(grep -- "error: rank 1: " <<<"$err")"
