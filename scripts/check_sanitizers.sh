#!/usr/bin/env bash
# Builds the project with clang under AddressSanitizer and UndefinedBehaviorSanitizer (and
# GRASP_ASSERT on), runs the unit suites in it, then runs every libFuzzer target on its seed
# corpus for a fixed number of inputs with a fixed seed, so that the same code gets the same
# inputs on every machine (under 2 min in all). Part of the README's test command (and so of CI).
# A finding fails the run.
#
# Usage: bash scripts/check_sanitizers.sh [BUILD_DIR]     (default build-sanitize)
#   GRASP_FUZZ_SECONDS=S    fuzz each target for S seconds instead (longer local runs; 0 skips
#                           fuzzing)
#   GRASP_FUZZ_STATS=FILE   append each target's executions and coverage to FILE
#   GRASP_SKIP_SUITES=1     fuzz only
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-sanitize}
seconds=${GRASP_FUZZ_SECONDS:-}
# inputs per target in the default run: about 30 s for the slow mesh loaders under ASan on the
# 2-core VM, a few seconds for the rest
declare -A runs=([mesh_obj]=600 [mesh_stl]=3000 [mesh_ply]=20000 [mesh_off]=20000
                 [contacts]=50000 [gripper_yaml]=20000 [urdf]=10000 [plan_config]=10000
                 [plan_document]=20000 [masses]=20000)
shared=${GRASP_SHARED_DIR:-$PWD/../shared}

# the build: every library, the unit suites, the fuzz targets and the benchmarks (compiled
# only, so that they keep building: the Release suite does not build them)
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGRASP_SANITIZE=address,undefined -DGRASP_ENABLE_ASSERTS=ON -DGRASP_BUILD_FUZZERS=ON \
  -DGRASP_BUILD_TESTS=ON -DGRASP_BUILD_BENCHMARKS=ON -DGRASP_SHARED_DIR="$shared" \
  > "$build.configure.log" ||
  { cat "$build.configure.log"; exit 1; }
suites=(common_tests geometry_tests database_tests evaluator_tests gripper_tests planner_tests
        io_tests report_tests bench_tests validate_tests apps_tests)
targets=(mesh_obj mesh_stl mesh_ply mesh_off contacts gripper_yaml urdf plan_config plan_document
         masses)
fuzzers=()
for t in "${targets[@]}"; do fuzzers+=("fuzz_$t"); done
# (apps_tests runs the `grasp` command it is built with)
cmake --build "$build" -j2 --target "${suites[@]}" grasp "${fuzzers[@]}" grasp_benchmarks

# the unit suites: any sanitizer report ends the run with its stack trace
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
[ "${GRASP_SKIP_SUITES:-0}" = 1 ] && suites=()
# apps_tests: only the commands' physics validation and hostile input (the MuJoCo scene code and
# the error paths); its browser, database and YCB cases take most of its 6 minutes in Release and
# stay there (CI budget: docs/tests.md); [release_only]: the Allegro validation, whose planned
# grasps (and so which of them hold) depend on the compiler's floating point (the sanitizer
# build's plan held 1 of 3 where the Release build's holds 2)
declare -A specs=([apps_tests]="[validate]~[slow]~[.]~[release_only],[hostile]~[slow]~[.]")
# one suite: its log in BUILD/SUITE.log, "EXIT SECONDS" in BUILD/SUITE.status
run_suite() {
  local suite=$1 start=$SECONDS code=0
  # ~[slow]: the whole-YCB plan stays in the Release suite (minutes under ASan); ~[.]: a test
  # spec would otherwise also run the hidden stress tests
  "$build/tests/$suite" "${specs[$suite]:-~[slow]~[.]}" --reporter compact > "$build/$suite.log" 2>&1 ||
    code=$?
  [ "$code" = 77 ] && code=0  # 77: every test case skipped itself (tests/skip.h)
  echo "$code $((SECONDS - start))" > "$build/$suite.status"
}
# two lanes, one per core, of about equal length (in s under ASan on the 2-core VM: planner 410,
# evaluator 320, apps 160, validate 80, the rest 30 together); each suite is single-threaded
# but for a few thread-count cases
lane_a=(planner_tests validate_tests common_tests database_tests bench_tests)
lane_b=(evaluator_tests apps_tests geometry_tests gripper_tests io_tests report_tests)
in_suites() { local s; for s in "${suites[@]}"; do [ "$s" = "$1" ] && return 0; done; return 1; }
lane() { local s; for s in "$@"; do in_suites "$s" && run_suite "$s"; done; }
for suite in "${suites[@]}"; do rm -f "$build/$suite.status"; done
lane "${lane_a[@]}" & pid_a=$!
lane "${lane_b[@]}" & pid_b=$!
wait "$pid_a" "$pid_b" || true
for suite in "${suites[@]}"; do
  read -r code took < "$build/$suite.status" 2>/dev/null || { code=missing; took=0; }
  if [ "$code" != 0 ]; then
    tail -60 "$build/$suite.log"; echo "check_sanitizers: $suite failed (exit $code)"; exit 1
  fi
  grep -E "^(All tests passed|Passed|test cases)" "$build/$suite.log" | tail -1
  echo "check_sanitizers: $suite: $took s"
done

# the fuzz targets, each on its seed corpus (copied: libFuzzer adds what it finds)
[ "${seconds:-1}" != 0 ] || exit 0
corpus=$build/corpus
rm -rf "$corpus"
seed() {  # seed TARGET FILE...
  mkdir -p "$corpus/$1"
  for f in "${@:2}"; do [ -f "$f" ] && cp "$f" "$corpus/$1/" 2>/dev/null || true; done
}
seed mesh_obj data/*.obj "$shared"/meshes/formats/*.obj "$shared"/meshes/malformed/invalid/*.obj
seed mesh_stl "$shared"/meshes/formats/*.stl
seed mesh_ply "$shared"/meshes/formats/*.ply "$shared"/meshes/malformed/invalid/*.ply
seed mesh_off "$shared"/meshes/formats/*.off "$shared"/meshes/malformed/invalid/*.off
seed contacts data/*.json
seed gripper_yaml configs/grippers/*.yaml
seed urdf "$shared"/grippers/*/*.urdf
seed plan_config configs/bench/*.yaml
seed plan_document tests/fuzz/seeds/plan_document/*.json
seed masses data/*.csv
for t in "${targets[@]}"; do
  seed "$t" tests/fuzz/regressions/"$t"/* 2>/dev/null
  if [ -n "$seconds" ]; then budget=(-max_total_time="$seconds"); what="$seconds s"
  else budget=(-runs="${runs[$t]}"); what="${runs[$t]} inputs"; fi
  echo "check_sanitizers: fuzzing $t ($what)"
  log=$build/fuzz_$t.log
  if ! "$build/tests/fuzz/fuzz_$t" "$corpus/$t" -seed=1 "${budget[@]}" -timeout=20 \
      -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 -close_fd_mask=3 \
      -artifact_prefix="$build/fuzz_$t-" > "$log" 2>&1; then
    tail -40 "$log"
    echo "check_sanitizers: fuzz_$t found a problem; keep the input under tests/fuzz/regressions/$t/"
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  echo "check_sanitizers: fuzz_$t: $runs executions, coverage $cov edges"
  if [ -n "${GRASP_FUZZ_STATS:-}" ]; then echo "$t $runs $cov" >> "$GRASP_FUZZ_STATS"; fi
done
echo "check_sanitizers: ok"
