#!/usr/bin/env bash
# Submits the shard array and the merge that waits for it.
# Usage: scripts/cluster/slurm_submit.sh SHARDS MESHES OUT_DIR [grasp db build OPTIONS]
#   e.g. scripts/cluster/slurm_submit.sh 8 ../shared/meshes/ycb ycb-db --gripper panda --ext obj
# The merged database is OUT_DIR/grasps.sqlite.
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,5p' "$0" >&2
  exit 2
fi
shards="$1" meshes="$2" out_dir="$3"
shift 3
cd "$(dirname "$0")/../.."
grasp="${GRASP:-$(pwd)/build/grasp}"
array=$(MESHES="$meshes" OUT_DIR="$out_dir" GRASP="$grasp" sbatch --parsable \
  --array="0-$((shards - 1))" --export=ALL scripts/cluster/slurm_db_build.sbatch "$@")
echo "shards: job $array"
sbatch --parsable --job-name=grasp-db-merge --dependency="afterok:$array" \
  --output="grasp-db-merge-%j.log" \
  --wrap="'$grasp' db merge '$out_dir/grasps.sqlite' '$out_dir'/shard-*-of-$shards.sqlite"
