#!/usr/bin/env bash
# A sharded `s2sim eval` on Slurm: a job array of N tasks, task i evaluating shard i/N into
# OUT/parts/i, and a merge job that starts once every task succeeded and writes the run folder OUT
# (docs/user_guide.md, "Sharded, MPI and Slurm runs").
#
#   scripts/slurm_eval.sh --shards 8 --out /shared/results/run [--s2sim PATH]
#       [--sbatch-args "--partition=gpu --gres=gpu:1 --time=4:00:00"] [--dry-run]
#       -- --split navtest --policy ... (the s2sim eval options)
#
# OUT and the scene store must be on a file system all nodes see. A task that was requeued or
# resubmitted resumes its part (--resume when the part already has a manifest).
set -euo pipefail

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
}

shards="" out="" sbatch_args="" dry_run=0
s2sim="$(cd "$(dirname "$0")/.." && pwd)/build/bin/s2sim"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --s2sim) s2sim="$2"; shift 2 ;;
    --sbatch-args) sbatch_args="$2"; shift 2 ;;
    --dry-run) dry_run=1; shift ;;
    --) shift; break ;;
    -h|--help) usage ;;
    *) echo "slurm_eval.sh: unknown option '$1' (the s2sim eval options go after --)" >&2; exit 2 ;;
  esac
done
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "slurm_eval.sh: --shards N: expected a positive integer, got '$shards'" >&2; exit 2
fi
[[ -n "$out" ]] || { echo "slurm_eval.sh: --out DIR is required" >&2; exit 2; }
[[ $# -gt 0 ]] || { echo "slurm_eval.sh: no s2sim eval options after --" >&2; exit 2; }
for a in "$@"; do
  case "$a" in
    --shard|--shard=*|--out|--out=*|-o|--mpi|--resume)
      echo "slurm_eval.sh: '$a' is set by the script; leave it out after --" >&2; exit 2 ;;
  esac
done
if [[ ! -x "$s2sim" ]]; then
  s2sim="$(command -v s2sim || true)"
  [[ -n "$s2sim" ]] || { echo "slurm_eval.sh: no s2sim binary (give --s2sim PATH)" >&2; exit 2; }
fi

mkdir -p "$out/parts/logs"
out="$(cd "$out" && pwd)"
q_s2sim=$(printf '%q' "$s2sim")
q_parts=$(printf '%q' "$out/parts")
q_eval=$(printf '%q ' "$@")

# The two job scripts, kept in the logs folder so a failed task can be resubmitted by hand.
jobs_dir="$out/parts/logs"
cat > "$jobs_dir/task.sh" <<TASK
#!/bin/bash
# Array task i of $shards: shard i/$shards into parts/i, resuming what an earlier attempt left.
set -e
i=\$SLURM_ARRAY_TASK_ID
part=$q_parts/\$i
resume=
if [ -f "\$part/manifest.json" ]; then resume=--resume; fi
exec $q_s2sim eval $q_eval--shard "\$i/$shards" --out "\$part" \$resume
TASK
merge="$q_s2sim merge"
for ((i = 0; i < shards; ++i)); do merge+=" $q_parts/$i"; done
merge+=" --out $(printf '%q' "$out")"
printf '#!/bin/bash\n# Merges the %s parts once every array task succeeded.\nexec %s\n' \
  "$shards" "$merge" > "$jobs_dir/merge.sh"
chmod +x "$jobs_dir/task.sh" "$jobs_dir/merge.sh"

run_sbatch() {
  if [[ $dry_run -eq 1 ]]; then
    { printf 'sbatch'; printf ' %q' $sbatch_args "$@"; printf '\n'; } >&2
    echo "DRYRUN-$RANDOM"
  else
    # shellcheck disable=SC2086  # --sbatch-args is a list of options
    sbatch --parsable $sbatch_args "$@"
  fi
}

array_job=$(run_sbatch --job-name=s2sim-eval --array="0-$((shards - 1))" \
  --output="$jobs_dir/eval-%a.out" "$jobs_dir/task.sh")
array_job="${array_job%%;*}"
merge_job=$(run_sbatch --job-name=s2sim-merge --dependency="afterok:$array_job" \
  --output="$jobs_dir/merge.out" "$jobs_dir/merge.sh")
merge_job="${merge_job%%;*}"

echo "submitted: eval array $array_job ($shards tasks), merge $merge_job (after all succeed)"
echo "logs: $jobs_dir/"
echo "a failed task I: resubmit it (its part resumes), then merge:"
echo "  sbatch $sbatch_args --array=I --output=$jobs_dir/eval-%a.out $jobs_dir/task.sh"
echo "  sbatch $sbatch_args --output=$jobs_dir/merge.out $jobs_dir/merge.sh"
