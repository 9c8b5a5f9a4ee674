#!/usr/bin/env bash
# Plans one shard of a grasp database: the step that every Slurm array task and every
# Kubernetes Indexed Job pod runs.
#
# Usage: SHARD_INDEX=I SHARD_COUNT=N MESHES=DIR|LIST OUT_DIR=DIR build_shard.sh [OPTIONS]
#   OPTIONS go to 'grasp db build' (e.g. --gripper panda --ext obj --config plan.yaml).
#   GRASP    the grasp binary (default: 'grasp' on PATH, else build/grasp of this repository)
#   SCRATCH  a node-local directory for the working database (default: $TMPDIR or /tmp)
#
# SQLite's WAL mode needs a local filesystem, so the shard database is built in SCRATCH and
# copied to OUT_DIR/shard-I-of-N.sqlite when the command ends (also after an interrupt). A rerun
# of the same task starts from that copy and resumes. Merge the shards afterwards with
#   grasp db merge grasps.sqlite OUT_DIR/shard-*-of-N.sqlite
set -euo pipefail
: "${SHARD_INDEX:?set SHARD_INDEX (0-based)}" "${SHARD_COUNT:?set SHARD_COUNT}"
: "${MESHES:?set MESHES to a mesh directory or list file}" "${OUT_DIR:?set OUT_DIR}"
if [ -z "${GRASP:-}" ]; then
  if command -v grasp > /dev/null; then GRASP=grasp
  else GRASP="$(cd "$(dirname "$0")/../.." && pwd)/build/grasp"; fi
fi
scratch="${SCRATCH:-${TMPDIR:-/tmp}}"
mkdir -p "$OUT_DIR" "$scratch"
shard_db="$OUT_DIR/shard-$SHARD_INDEX-of-$SHARD_COUNT.sqlite"
work_db="$(mktemp -d "$scratch/grasp-shard-XXXXXX")/shard.sqlite"
if [ -f "$shard_db" ]; then cp "$shard_db" "$work_db"; fi

status=0
"$GRASP" db build --meshes "$MESHES" --db "$work_db" --shard "$SHARD_INDEX/$SHARD_COUNT" "$@" \
  || status=$?
# the database is closed (one file) unless the process was killed: then its WAL is copied too
if [ -f "$work_db" ]; then
  cp "$work_db" "$shard_db.part"
  if [ -f "$work_db-wal" ]; then cp "$work_db-wal" "$shard_db.part-wal"; fi
  mv "$shard_db.part" "$shard_db"
  if [ -f "$shard_db.part-wal" ]; then mv "$shard_db.part-wal" "$shard_db-wal"; fi
fi
rm -rf "$(dirname "$work_db")"
exit "$status"
