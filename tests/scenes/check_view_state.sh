#!/usr/bin/env bash
# usage: check_view_state.sh MODE WORK SCENE SCENE_FLAGS...
# Runs SCENE into WORK/run, then
#   match     checks WORK/run/view.pvsm against the run (check_view_state.py:
#             files, radius dx/2, the frames' robust colour ranges, camera)
#   paraview  loads it in Debian's ParaView GUI under xvfb-run, without
#             Python: passes when ParaView reports no error and is still up
#             after 20 s; exits 77 (ctest: skipped, and says so) where
#             ParaView or xvfb-run is not installed
set -u
mode=$1; work=$2; scene=$3; shift 3
here=$(cd "$(dirname "$0")" && pwd)
if [[ $mode == paraview ]] && ! { command -v paraview && command -v xvfb-run; } >/dev/null; then
  echo "skipped: ParaView's GUI (Debian package paraview) or xvfb-run is not installed"; exit 77
fi
rm -rf "$work" && mkdir -p "$work" || exit 1
"$scene" "$@" --no-plots --out "$work/run" >"$work/run.log" 2>&1 || { echo "FAIL: the run failed"; tail -2 "$work/run.log"; exit 1; }
[[ -f "$work/run/view.pvsm" ]] || { echo "FAIL: no view.pvsm"; exit 1; }
if [[ $mode == match ]]; then exec /usr/bin/python3 "$here/check_view_state.py" "$work/run"; fi

xvfb-run -a -s "-screen 0 1280x900x24" paraview --state="$work/run/view.pvsm" >"$work/paraview.log" 2>&1 &
pid=$!
sleep 20
alive=0; kill -0 "$pid" 2>/dev/null && alive=1
pkill -TERM -P "$pid" 2>/dev/null; kill "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
errors=$(grep -E "ERR\||Could not|Failed to|cannot" "$work/paraview.log" | grep -v "XDG_RUNTIME_DIR" | head -3)
[[ -z "$errors" ]] || { echo "FAIL: ParaView reported: $errors"; exit 1; }
[[ $alive -eq 1 ]] || { echo "FAIL: ParaView exited while loading the state: $(tail -3 "$work/paraview.log")"; exit 1; }
echo "ok: ParaView loaded $work/run/view.pvsm without an error"
