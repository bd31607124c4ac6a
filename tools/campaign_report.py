#!/usr/bin/python3
"""Write DIR/report.md and its PNGs from DIR/summary.csv: outcomes and success rates per fault
kind and controller, error and latency distributions, false-alarm rate, failures.

    campaign_report.py DIR
"""
import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from campaign_metrics import OUTCOMES  # noqa: E402


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def values(rows, column):
    x = np.array([number(r.get(column)) for r in rows])
    return x[np.isfinite(x)]


def groups(rows, key):
    out = {}
    for r in rows:
        out.setdefault(r.get(key) or "-", []).append(r)
    return dict(sorted(out.items()))


def describe(x, unit):
    if len(x) == 0:
        return "no data"
    return (f"median {np.median(x):.3g} {unit}, 90th percentile {np.percentile(x, 90):.3g} {unit}, "
            f"max {np.max(x):.3g} {unit} ({len(x)} runs)")


def boxplot(path, rows, column, by, ylabel, title):
    data = {k: values(g, column) for k, g in groups(rows, by).items()}
    data = {k: v for k, v in data.items() if len(v)}
    if not data:
        return False
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.boxplot(list(data.values()), labels=list(data.keys()))
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def outcome_plot(path, rows):
    by = groups(rows, "group")
    fig, ax = plt.subplots(figsize=(7, 4))
    bottom = np.zeros(len(by))
    for outcome in OUTCOMES:
        counts = np.array([sum(r["outcome"] == outcome for r in g) for g in by.values()], dtype=float)
        if counts.any():
            ax.bar(list(by.keys()), counts, bottom=bottom, label=outcome)
            bottom += counts
    ax.set_ylabel("runs")
    ax.set_title("outcomes per fault kind / controller")
    ax.legend()
    plt.setp(ax.get_xticklabels(), rotation=20, ha="right")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_report(directory):
    directory = pathlib.Path(directory)
    with open(directory / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    name = ""
    for line in (directory / "manifest.txt").read_text().splitlines():
        if line.startswith("# campaign: "):
            name = line[len("# campaign: "):]
    for r in rows:
        r["group"] = f"{r.get('fault_kind') or '-'} / {r.get('controller') or '-'}"
    md = [f"# Campaign {name}", "",
          f"{len(rows)} runs (`manifest.txt`); one row per run in `summary.csv` and `summary.h5`; "
          "metrics are defined in docs/campaigns.md.", ""]

    counts = {o: sum(r["outcome"] == o for r in rows) for o in OUTCOMES}
    md += ["## Outcomes", "", "| outcome | runs |", "|---|---|"]
    md += [f"| {o} | {n} |" for o, n in counts.items() if n]
    md += ["", "Success = the flight completed (not diverged, not out of the envelope, not interrupted).", "",
           "| fault kind | controller | runs | completed | success rate |", "|---|---|---|---|---|"]
    for _, g in groups(rows, "group").items():
        done = sum(r["outcome"] == "completed" for r in g)
        md.append(f"| {g[0].get('fault_kind') or '-'} | {g[0].get('controller') or '-'} | {len(g)} | {done} | "
                  f"{100.0 * done / len(g):.0f} % |")
    outcome_plot(directory / "outcomes.png", rows)
    md += ["", "![outcomes](outcomes.png)", ""]

    md += ["## Errors", ""]
    plots = [("max_altitude_loss_m", "m", "max altitude loss after the fault", "altitude_loss.png"),
             ("wings_level_recovery_s", "s", "time to wings level (|phi| < 5 deg for 10 s)", "recovery.png"),
             ("control_effort_rms_deg", "deg", "control effort (RMS command change)", "effort.png")]
    for column, unit, title, png in plots:
        md.append(f"- {title}: {describe(values(rows, column), unit)}")
        if boxplot(directory / png, rows, column, "group", f"{column}", title):
            md.append(f"\n  ![{column}]({png})\n")
    tracking = [c for c in (rows[0].keys() if rows else []) if "_rms_err_p" in c]
    if tracking:
        md += ["", "Tracking errors (RMS per flight phase; phases split at the scenario's reference events):", "",
               "| signal, phase | " + " | ".join(groups(rows, "group").keys()) + " |",
               "|---|" + "---|" * len(groups(rows, "group"))]
        for c in sorted(tracking):
            cells = [f"{np.median(values(g, c)):.3g}" if len(values(g, c)) else "-"
                     for g in groups(rows, "group").values()]
            md.append(f"| {c} (median) | " + " | ".join(cells) + " |")
    else:
        md += ["", "No run logged /control/reference: tracking errors are not available (open-loop runs)."]

    md += ["", "## Fault classification", ""]
    fdi = [r for r in rows if r.get("has_fdi") == "true"]
    if fdi:
        faulty = [r for r in fdi if r.get("fault_kind") != "none"]
        alarms = sum(r.get("fdi_false_alarm") == "true" for r in fdi)
        md.append(f"- false-alarm rate: {alarms} of {len(fdi)} runs ({100.0 * alarms / len(fdi):.1f} %) "
                  "classified a fault before any was injected")
        md.append(f"- detection latency: {describe(values(faulty, 'fdi_detection_latency_s'), 's')}")
        md.append(f"- classification latency (mode settled): {describe(values(faulty, 'fdi_latency_s'), 's')}")
        md += ["", "| fault kind | final mode | runs |", "|---|---|---|"]
        pairs = {}
        for r in faulty:
            key = (r["fault_kind"], r.get("fdi_final_mode", ""))
            pairs[key] = pairs.get(key, 0) + 1
        md += [f"| {k} | {m} | {n} |" for (k, m), n in sorted(pairs.items())]
        if boxplot(directory / "latency.png", faulty, "fdi_latency_s", "group", "s", "classification latency"):
            md += ["", "![latency](latency.png)"]
    else:
        md.append("No run logged /fdi: classification results, latency and false-alarm rate are not available.")

    md += ["", "## Speed", "", f"- real-time factor: {describe(values(rows, 'real_time_factor'), 'x')}",
           f"- wall time per run: {describe(values(rows, 'wall_time_s'), 's')}"]

    failed = [r for r in rows if r["exit_code"] != "0"]
    md += ["", "## Failures", ""]
    if failed:
        md += [f"{len(failed)} runs exited non-zero (2 usage, 3 diverged, 4 I/O, 130 interrupted, "
               "other: crashed) or never ended; their logs are kept in `logs/`.", "",
               "| run | exit | outcome | message |", "|---|---|---|---|"]
        md += [f"| {r['run_id']} | {r['exit_code'] or '-'} | {r['outcome']} | {r['message'].replace('|', '/')} |"
               for r in failed]
    else:
        md.append("None: every run exited 0.")
    (directory / "report.md").write_text("\n".join(md) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: campaign_report.py DIR")
    write_report(sys.argv[1])
