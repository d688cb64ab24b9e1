#!/usr/bin/env bash
# usage: check_scene_run.sh RANKS TOLERANCE METRIC BUILD_DIR SCENE [flags]
# Runs SCENE on one process (2 threads) and with mpirun on RANKS ranks
# (1 thread each), over its whole default run, and checks (check_scene_run.py):
#   the scene's validation METRIC (a key path in run.json's "validation")
#   agrees within TOLERANCE; both runs end at the same time;
#   every frame's .pvtp opens in VTK with all the fluid's particles, each id
#   once; fluid.pvd names the .pvtp files; run.json "parallel" gives RANKS.
set -euo pipefail
ranks=$1; tolerance=$2; metric=$3; build=$4; scene=$5; shift 5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/scenes/$scene" --threads 2 --no-plots --out "$work/serial" "$@" >/dev/null
mpirun --quiet --oversubscribe -np "$ranks" "$build/scenes/$scene" --threads 1 --no-plots --out "$work/ranks" "$@" >/dev/null
exec /usr/bin/python3 "$(dirname "$0")/check_scene_run.py" "$work/serial" "$work/ranks" "$ranks" "$metric" "$tolerance"
