#!/usr/bin/env bash
# One run of a campaign: campaign_run.sh DIR RUN_ID. Reads the run's line from
# DIR/manifest.txt, flies it with b747sim ($B747SIM) into DIR/logs/RUN_ID.h5, keeps its
# messages in DIR/logs/RUN_ID.out and records how it ended in DIR/logs/RUN_ID.run
# (exit_code, wall_time_s, host). Exits with b747sim's exit code, so GNU parallel's joblog
# and Slurm see it.
set -uo pipefail

dir=$1
id=$2
manifest=$dir/manifest.txt
line=$(awk -F'\t' -v id="$id" '$1 == id && !/^#/ { print; exit }' "$manifest")
if [[ -z $line ]]; then
  echo "campaign_run.sh: run '$id' is not in $manifest" >&2
  exit 2
fi
IFS=$'\t' read -r -a fields <<<"$line"
scenario=${fields[1]}
[[ $scenario == /* ]] || scenario=$(dirname "$manifest")/$scenario
args=()
for assignment in "${fields[@]:2}"; do args+=(--set "$assignment"); done

record=$dir/logs/$id.run
rm -f "$record"
start=$EPOCHREALTIME
"${B747SIM:?B747SIM must name the b747sim executable}" "$scenario" -o "$dir/logs/$id.h5" "${args[@]}" \
  >"$dir/logs/$id.out" 2>&1
code=$?
end=$EPOCHREALTIME
# written last and renamed into place: a record exists only for a run that ended
printf 'exit_code=%d\nwall_time_s=%s\nhost=%s\n' "$code" \
  "$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.4f", b - a }')" "$(hostname -s)" >"$record.partial"
mv "$record.partial" "$record"
exit "$code"
