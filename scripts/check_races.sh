#!/usr/bin/env bash
# Data-race check of the parallel paths: clang's ThreadSanitizer with LLVM's OpenMP runtime and
# its Archer tool (which tells TSan about OpenMP's synchronisation). Not part of CI (a third
# build); README.md, "Sanitizers and fuzzing", has the last result.
#
# Usage: bash scripts/check_races.sh [BUILD_DIR]     (default build-tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-tsan}
case $build in /*) ;; *) build=$PWD/$build ;; esac
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGRASP_SANITIZE=thread -DGRASP_BUILD_PYTHON=OFF > "$build.configure.log" ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j2 --target grasp planner_tests

export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
export TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=0 report_signal_unsafe=0"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/meshes" && cp data/*.obj "$work/meshes/"
grasp=$build/grasp
run() {  # run NAME COMMAND...: the command's output into NAME.log
  echo "check_races: $1"
  "${@:2}" > "$work/$1.log" 2>&1 || { tail -30 "$work/$1.log"; exit 1; }
}
run plan_panda "$grasp" plan --mesh data/can.obj --gripper panda --samples 200 --top 5 \
  --threads 2 --out "$work/p.json"
run plan_hand3 "$grasp" plan --mesh data/can.obj --gripper hand3 --samples 100 --top 5 \
  --threads 2 --out "$work/h.json"
if [ -f ../shared/grippers/robotiq_2f85/robotiq_2f85.urdf ]; then
  run plan_robotiq "$grasp" plan --mesh data/can.obj --gripper configs/grippers/robotiq_2f85.yaml \
    --samples 60 --top 3 --threads 2 --out "$work/r.json"
fi
run eval_batch "$grasp" eval --mesh data/can.obj --contacts "$work/p.json" --threads 2 \
  --json "$work/e.json"
run db_build "$grasp" db build --meshes "$work/meshes" --db "$work/t.sqlite" --gripper panda \
  --samples 80 --top 3 --jobs 2 --threads 2
run bench "$grasp" bench --objects "$work/meshes" --config configs/bench/panda.yaml --threads 2
run planner_tests "$build/tests/planner_tests" "~[slow]~[.]"
races=$(cat "$work"/*.log | grep -c "WARNING: ThreadSanitizer" || true)
if [ "$races" -gt 0 ]; then
  grep -h -A30 "WARNING: ThreadSanitizer" "$work"/*.log | head -80
  echo "check_races: $races reports"
  exit 1
fi
echo "check_races: ok, no data race reported"
