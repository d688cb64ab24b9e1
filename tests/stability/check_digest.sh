#!/usr/bin/env bash
# usage: check_digest.sh DIGEST_TOOL EXPECTED SCENE FLAGS...
# Runs sph_state_digest SCENE FLAGS on 1 and on 2 threads; passes when both
# print the EXPECTED digest (recorded before the refactor it guards).
tool=$1; expected=$2; scene=$3; shift 3
for threads in 1 2; do
  out=$("$tool" "$scene" "$@" --threads "$threads" 2>&1)
  code=$?
  digest=$(grep -o 'state digest [0-9a-f]*' <<<"$out" | awk '{print $3}')
  if [[ $code -ne 0 || "$digest" != "$expected" ]]; then
    echo "FAIL: $scene $* --threads $threads: exit $code, digest '${digest}', expected $expected"
    tail -3 <<<"$out"
    exit 1
  fi
done
echo "ok: $scene $*: digest $expected on 1 and 2 threads"
