#!/usr/bin/env bash
# usage: check_exit.sh EXPECTED_CODE EXPECTED_TEXT COMMAND...
# Runs COMMAND; passes when it exits with EXPECTED_CODE and its stderr holds
# EXPECTED_TEXT on a single line.
expected=$1; text=$2; shift 2
err=$("$@" 2>&1 >/dev/null); code=$?
if [[ $code -ne $expected ]]; then echo "exit code $code, expected $expected: $err"; exit 1; fi
if ! grep -qF -- "$text" <<<"$err"; then echo "stderr lacks '$text': $err"; exit 1; fi
echo "ok: exit $code: $(grep -F -- "$text" <<<"$err" | head -1)"
