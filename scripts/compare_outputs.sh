#!/usr/bin/env bash
# Runs the README's examples, the demo data and the YCB objects through two `grasp` binaries and
# diffs what they write (timing fields aside). For refactorings that must not change any output.
#
# Usage: scripts/compare_outputs.sh OLD_BINARY NEW_BINARY [WORK_DIR]
#   e.g. scripts/compare_outputs.sh /tmp/grasp-main build/grasp
# Exit code 0 when every output is the same, 1 when something differs (the diffs are printed),
# 2 for bad usage. YCB cases are skipped with a message when ../shared is absent.
set -uo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,8p' "$0"
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d /tmp/grasp-compare.XXXXXX)}
repo=$(cd "$(dirname "$0")/.." && pwd)
shared="$repo/../shared"
python=/usr/bin/python3
[ -x "$python" ] || python=python3
mkdir -p "$work"

# Runs every case with one binary into OUT; stdout and the exit code of each case are kept.
run_all() {
  local grasp=$1 out=$2
  rm -rf "$out"
  mkdir -p "$out"
  cd "$repo" || exit 2
  local n=0
  run() {  # run NAME COMMAND...: stdout to NAME.out, exit code to NAME.rc
    local name=$1
    shift
    "$@" >"$out/$name.out" 2>"$out/$name.err"
    echo $? >"$out/$name.rc"
    n=$((n + 1))
  }
  # grasp eval: the README's box, every contacts file of data/, the options that change S
  run eval_box4 "$grasp" eval --mesh data/box_2x2x5.obj --contacts data/box_4contacts.json
  run eval_box4_files "$grasp" eval --mesh data/box_2x2x5.obj --contacts data/box_4contacts.json \
    --gravity 0,0,-0.1 --surface-out "$out/box_surface.ply" --json "$out/box_result.json" \
    --scene-out "$out/box_scene.ply"
  run eval_box5 "$grasp" eval --mesh data/box_2x2x5.obj --contacts data/box_5contacts.json \
    --mu-disturbance inf --directions geodesic:2
  run eval_grasps "$grasp" eval --mesh data/box_2x2x5.obj --contacts data/box_grasps.json \
    --threads 2 --json "$out/box_grasps.json" --surface-out "$out/box_grasps_s.ply"
  run eval_lshape "$grasp" eval --mesh data/lshape.obj --contacts data/lshape_contacts.json \
    --algorithm paper --task-region box:-10,-10,-10,10,10,0 --offset-wrench 0,0,0,0,0,0.01
  run eval_naive "$grasp" eval --mesh data/box_2x2x5.obj --contacts data/box_4contacts.json \
    --algorithm naive --edges 6 --mu 0.5 --directions grid:15
  # grasp plan: the README's can, the demo objects with every gripper and sampler, a config
  run plan_can "$grasp" plan --mesh data/can.obj --gripper panda --samples 300 --top 10 \
    --out "$out/can_grasps.json" --threads 2
  run plan_can_csv "$grasp" plan --mesh data/can.obj --gripper panda --samples 300 --top 10 \
    --out "$out/can_grasps.csv" --threads 2
  run plan_bracket "$grasp" plan --mesh data/bracket.obj --gripper generic --samples 200 \
    --score epsilon --threads 2
  run plan_can_hand3 "$grasp" plan --mesh data/can.obj --gripper hand3 --samples 150 --threads 2
  run plan_can_hand4 "$grasp" plan --mesh data/can.obj --gripper configs/grippers/hand4.yaml \
    --samples 150 --score volume --mu-disturbance inf --threads 2
  run plan_can_set "$grasp" plan --mesh data/can.obj --sampler contact_set --set-contacts 4 \
    --samples 200 --threads 2
  run plan_can_table "$grasp" plan --mesh data/can.obj --gripper panda --samples 200 \
    --table 0,0,1,-0.05 --gravity 0,0,-0.1 --opening-margin inf --threads 2
  run plan_config "$grasp" plan --mesh data/bracket.obj --config configs/bench/hand4.yaml --threads 2
  for c in configs/bench/*.yaml; do
    run "plan_config_$(basename "$c" .yaml)" "$grasp" plan --mesh data/can.obj --config "$c" \
      --samples 60 --threads 2
  done
  # grasp db: build over the demo objects, read it every way, export, merge; report and bench
  run db_build "$grasp" db build --meshes data/planning_objects.txt --gripper panda --samples 150 \
    --top 8 --db "$out/demo.sqlite" --threads 2 --quiet
  run db_query "$grasp" db query --db "$out/demo.sqlite"
  run db_query_csv "$grasp" db query --db "$out/demo.sqlite" --format csv --top 3
  run db_query_can "$grasp" db query --db "$out/demo.sqlite" --object can --min-score 0.02
  run db_stats "$grasp" db stats --db "$out/demo.sqlite" --format json
  run db_stats_csv "$grasp" db stats --db "$out/demo.sqlite" --format csv
  run db_export "$grasp" db export --db "$out/demo.sqlite" --out "$out/export_json"
  run db_export_csv "$grasp" db export --db "$out/demo.sqlite" --out "$out/export_csv" --format csv
  run report_plan "$grasp" report --plan "$out/can_grasps.json" --out "$out/report_plan"
  run report_db "$grasp" report --db "$out/demo.sqlite" --out "$out/report_db" --top 5
  run bench "$grasp" bench --objects data/planning_objects.txt --config configs/bench/antipodal.yaml \
    --config configs/bench/contact_set.yaml --threads 2 --json "$out/bench.json" \
    --csv "$out/bench.csv" --html "$out/bench.html" --quiet
  # the YCB objects (../shared): one plan each, a database of all and its report
  if [ -d "$shared/meshes/ycb" ]; then
    for d in "$shared"/meshes/ycb/*/; do
      name=$(basename "$d")
      run "ycb_plan_$name" "$grasp" plan --mesh "$d/textured.obj" --gripper panda --samples 150 \
        --top 5 --threads 2
    done
    run ycb_db "$grasp" db build --meshes "$shared/meshes/ycb" --ext obj --gripper panda \
      --samples 100 --top 5 --db "$out/ycb.sqlite" --threads 2 --jobs 2 --quiet
    run ycb_query "$grasp" db query --db "$out/ycb.sqlite" --format csv
    run ycb_report "$grasp" report --db "$out/ycb.sqlite" --out "$out/ycb_report" --top 3
    run ycb_plan_hand "$grasp" plan --mesh "$shared/meshes/ycb/005_tomato_soup_can/textured.obj" \
      --gripper hand4 --samples 100 --top 5 --threads 2
  else
    echo "compare_outputs: SKIPPED the YCB cases: $shared/meshes/ycb is absent" >&2
  fi
  # the databases themselves: every table but the times, as text
  for db in "$out"/*.sqlite; do
    "$python" - "$db" >"$db.dump" <<'PY'
import sqlite3, sys
con = sqlite3.connect(sys.argv[1])
names = dict(con.execute("SELECT id, name FROM objects"))
for (table,) in con.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name"):
    cols = [r[1] for r in con.execute(f"PRAGMA table_info({table})")]
    keep = [c for c in cols if c not in ("created", "finished", "seconds", "plan_json", "id")]
    print(table, keep)
    rows = []
    for row in con.execute(f"SELECT {','.join(keep)} FROM {table}"):
        # ids depend on the order objects finished in: name objects instead
        row = tuple(names.get(v, v) if c == "object_id" else v for c, v in zip(keep, row))
        rows.append(repr(row))
    print("\n".join(sorted(rows)))
PY
    rm -f "$db" "$db-wal" "$db-shm"
  done
  echo "$n cases" >"$out/cases"
}

# Removes what depends on the clock, so that two runs of the same binary compare equal.
normalise() {
  "$python" - "$1" "$2" <<'PY'
import json, os, re, sys
timing = {"seconds", "search_seconds", "final_seconds", "first_force_closure_seconds",
          "candidates_per_second", "evaluated_per_second", "cpu_seconds", "wall_seconds",
          "created", "finished", "mean_seconds", "first_force_closure"}
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in timing and "per_second" not in k
                and "seconds" not in k}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
number = re.compile(r"-?\d+(\.\d+)?(e[-+]?\d+)?")
for root, _, files in os.walk(sys.argv[1]):
    for f in files:
        path = os.path.join(root, f)
        text = open(path, encoding="utf-8", errors="replace").read()
        text = text.replace(sys.argv[1], "OUT").replace(sys.argv[2], "GRASP")
        base = os.path.basename(path)
        if base.endswith(".err"):
            # progress lines and timings on stderr
            text = "\n".join(number.sub("N", l) for l in text.splitlines()
                             if "[" not in l or "error" in l or "warning" in l)
        elif base.startswith("bench") or base.startswith("db_build") or base.startswith("ycb_db"):
            # timings in tables and charts: numbers masked, column padding squeezed
            if not base.endswith(".json"):
                text = re.sub(r" +", " ", number.sub("N", text))
        if f.endswith(".json") or (f.endswith(".out") and text.lstrip()[:1] in "[{"):
            try:
                text = json.dumps(strip(json.loads(text)), indent=1)
            except ValueError:
                pass
        elif f.endswith(".csv") and base.startswith("bench"):
            text = number.sub("N", text)
        elif "," in text.split("\n", 1)[0] and "seconds" in text.split("\n", 1)[0]:
            # CSV with timing columns: blank them
            lines = text.splitlines()
            drop = [i for i, c in enumerate(lines[0].split(",")) if "seconds" in c]
            text = "\n".join(",".join("" if i in drop else c for i, c in enumerate(l.split(",")))
                              for l in lines)
        elif f.endswith(".out"):
            # summaries: "... in 0.7 s"
            text = re.sub(r"in \d+(\.\d+)? s", "in N s", text)
            text = re.sub(r"\d+(\.\d+)? grasps/s", "N grasps/s", text)
        open(path, "w", encoding="utf-8").write(text)
PY
}

echo "compare_outputs: old $old, new $new, outputs in $work"
run_all "$old" "$work/old"
run_all "$new" "$work/new"
normalise "$work/old" "$old"
normalise "$work/new" "$new"
if diff -r "$work/old" "$work/new" >"$work/diff.txt"; then
  echo "compare_outputs: no difference in $(cat "$work/new/cases")"
  exit 0
fi
echo "compare_outputs: outputs differ:"
head -200 "$work/diff.txt"
exit 1
