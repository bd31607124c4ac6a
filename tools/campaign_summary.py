#!/usr/bin/python3
"""Summarise a campaign directory: one row per manifest run into DIR/summary.csv and
DIR/summary.h5, the runs that failed into DIR/failures.txt, the report into DIR/report.md.

    campaign_summary.py DIR                    # write all that, print outcomes and failures
    campaign_summary.py --report-failures DIR  # only print outcomes and failures

Both exit 1 when a run failed, 0 otherwise.

Failures are runs whose b747sim exit code was not 0 (2 usage, 3 diverged, 4 I/O,
130 interrupted, anything else a crash) and runs that never ended. See docs/campaigns.md.
"""
import argparse
import csv
import math
import multiprocessing
import os
import pathlib
import sys

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import campaign_metrics  # noqa: E402

MAGIC = "# b747sim campaign manifest, format 1"
LEADING = ["run_id", "outcome", "exit_code", "message"]


def read_manifest(path):
    """(campaign name, [(run id, [key=value, ...])]) of a manifest b747sim wrote."""
    lines = pathlib.Path(path).read_text().split("\n")
    if not lines or lines[0] != MAGIC:
        raise SystemExit(f"{path}:1:1: not a b747sim campaign manifest")
    name, runs = "", []
    for line in lines[1:]:
        if line.startswith("# campaign: "):
            name = line[len("# campaign: "):]
        elif line and not line.startswith("#"):
            fields = line.split("\t")
            runs.append((fields[0], fields[2:]))
    return name, runs


def read_record(path):
    """The runner's key=value record of a run that ended, or None."""
    try:
        text = pathlib.Path(path).read_text()
    except FileNotFoundError:
        return None
    values = dict(line.split("=", 1) for line in text.splitlines() if "=" in line)
    return {"exit_code": int(values["exit_code"]), "wall_time_s": float(values["wall_time_s"]),
            "host": values.get("host", "")}


def axis_columns(runs):
    """{run id: {"axis:<key>": value}} for the override keys whose value varies across runs."""
    values = {}
    for run_id, overrides in runs:
        for assignment in overrides:
            key, value = assignment.split("=", 1)
            values.setdefault(key, {})[run_id] = value
    varying = [k for k, v in values.items()
               if len(set(v.values())) > 1 or len(v) != len(runs)]
    return {run_id: {f"axis:{k}": values[k].get(run_id, "") for k in varying} for run_id, _ in runs}


def one_row(args):
    directory, run_id = args
    logs = pathlib.Path(directory) / "logs"
    record = read_record(logs / f"{run_id}.run")
    row = campaign_metrics.run_metrics(logs / f"{run_id}.h5", record)
    if row["outcome"] == "failed" and record is not None and record["exit_code"] != 0:
        code = record["exit_code"]
        what = f"exit {code}" + (f" (signal {code - 128})" if code > 128 else "")
        out = logs / f"{run_id}.out"
        lines = out.read_text(errors="replace").strip().splitlines() if out.exists() else []
        row["message"] = ": ".join([what] + lines[-1:] + [row["message"]])
    return {"run_id": run_id, **row}


def is_failure(row):
    return row["exit_code"] is None or row["exit_code"] != 0


def column_order(rows, axes):
    seen = []
    for row in rows:
        for key in row:
            if key not in seen:
                seen.append(key)
    axis_keys = list(next(iter(axes.values()), {}).keys())
    rest = [k for k in seen if k not in LEADING and k not in axis_keys]
    return LEADING + axis_keys + rest


def text_of(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "" if math.isnan(value) else f"{value:.6g}"
    if isinstance(value, list):
        return " ".join(value)
    return str(value)


def write_h5(path, name, columns, rows):
    with h5py.File(path, "w") as f:
        f.attrs["campaign"] = name
        f.attrs["columns"] = columns
        group = f.create_group("runs")
        for column in columns:
            values = [row.get(column) for row in rows]
            numeric = [v for v in values if v is not None and v != ""]
            if numeric and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in numeric):
                data = np.array([math.nan if v is None or v == "" else float(v) for v in values])
                group.create_dataset(column, data=data)
            elif numeric and all(isinstance(v, bool) for v in numeric):
                group.create_dataset(column, data=np.array([-1 if v is None else int(v) for v in values],
                                                           dtype=np.int8))
            else:
                group.create_dataset(column, data=[text_of(v) for v in values],
                                     dtype=h5py.string_dtype())


def summarize(directory):
    directory = pathlib.Path(directory)
    name, runs = read_manifest(directory / "manifest.txt")
    axes = axis_columns(runs)
    jobs = [(str(directory), run_id) for run_id, _ in runs]
    workers = min(os.cpu_count() or 1, max(1, len(jobs) // 16))
    if workers > 1:
        with multiprocessing.Pool(workers) as pool:
            rows = pool.map(one_row, jobs, chunksize=8)
    else:
        rows = [one_row(j) for j in jobs]
    for row in rows:
        row.update(axes[row["run_id"]])
    columns = column_order(rows, axes)
    with open(directory / "summary.csv", "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(columns)
        for row in rows:
            writer.writerow([text_of(row.get(c)) for c in columns])
    write_h5(directory / "summary.h5", name, columns, rows)
    with open(directory / "failures.txt", "w") as out:
        for row in rows:
            if is_failure(row):
                code = "-" if row["exit_code"] is None else row["exit_code"]
                out.write(f"{row['run_id']}\texit {code}\t{row['outcome']}\t{text_of(row.get('message'))}\n")
    return rows


def report_failures(directory):
    directory = pathlib.Path(directory)
    with open(directory / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    counts = {}
    for row in rows:
        counts[row["outcome"]] = counts.get(row["outcome"], 0) + 1
    failed = [r for r in rows if r["exit_code"] != "0"]
    print(f"{len(rows)} runs: " + ", ".join(f"{n} {k}" for k, n in sorted(counts.items())))
    if failed:
        print(f"{len(failed)} failed (exit code not 0), listed in {directory / 'failures.txt'}:")
        for r in failed[:20]:
            print(f"  {r['run_id']}: exit {r['exit_code'] or '-'} {r['outcome']}: {r['message']}")
        if len(failed) > 20:
            print(f"  ... and {len(failed) - 20} more")
    print(f"summary {directory / 'summary.csv'}, report {directory / 'report.md'}")
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("directory")
    parser.add_argument("--report-failures", action="store_true",
                        help="only print outcomes and failures from DIR/summary.csv")
    args = parser.parse_args()
    if not args.report_failures:
        summarize(args.directory)
        import campaign_report  # matplotlib is slow to import: only when a report is written
        campaign_report.write_report(args.directory)
    return report_failures(args.directory)


if __name__ == "__main__":
    sys.exit(main())
