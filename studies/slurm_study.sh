#!/bin/bash
# A stochrail study spread over a Slurm job array: task K of N runs share K/N of the samples into
# its own folder; a dependent job merges the shards and post-processes.
#
#   stochrail track modes --turnout cn18-07009 > /dev/null      # once: fill the shared modal cache
#   JOB=$(sbatch --parsable studies/slurm_study.sh)              # N array tasks
#   sbatch --dependency=afterok:$JOB --wrap "stochrail merge study-out-shard-* --out study-out"
#
# STUDY: a study file (empty: the built-in seed study). STOCHRAIL_CACHE: a folder every node sees,
# so that the modal model (≈ 2 min, ~120 MB) is computed once; every shard records its hash and
# `merge` refuses shards built on different models.
#SBATCH --job-name=stochrail-study
#SBATCH --array=1-10
#SBATCH --cpus-per-task=4
#SBATCH --mem=4G
#SBATCH --time=01:00:00
#SBATCH --output=stochrail-study-%A_%a.log
set -euo pipefail
N=${SLURM_ARRAY_TASK_COUNT:-10}
K=${SLURM_ARRAY_TASK_ID:?run as a job array}
export STOCHRAIL_CACHE=${STOCHRAIL_CACHE:-$HOME/.cache/stochrail}
stochrail study ${STUDY:-} --shard "$K/$N" --out "study-out-shard-$K" --threads "${SLURM_CPUS_PER_TASK:-1}"
