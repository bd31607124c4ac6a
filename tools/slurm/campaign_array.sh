#!/usr/bin/env bash
# One Slurm array task of a campaign: campaign_array.sh DIR RUNS_PER_TASK. Task i flies runs
# i*M .. i*M+M-1 of DIR/manifest.txt with GNU parallel, as many at a time as the task has
# CPUs, resumable through its own joblog (DIR/slurm/joblog.<i>.tsv). Submitted by
# tools/campaign --slurm, which passes the environment (B747SIM, B747SIM_TOOLS) along.
#SBATCH --job-name=b747sim-campaign
set -euo pipefail

dir=$1
per_task=$2
task=${SLURM_ARRAY_TASK_ID:?campaign_array.sh runs as a Slurm array task}
# sbatch runs a copy of this script from its spool directory: tools/campaign names the tools
tools=${B747SIM_TOOLS:?B747SIM_TOOLS must name the tools/ directory}
first=$((task * per_task + 1))
last=$((first + per_task - 1))

awk -F'\t' '!/^#/ && NF { print $1 }' "$dir/manifest.txt" | sed -n "${first},${last}p" |
  parallel --will-cite --jobs "${SLURM_CPUS_PER_TASK:-1}" --joblog "$dir/slurm/joblog.$task.tsv" --resume \
    "$tools/campaign_run.sh" "$dir" {}
