"""Per-run metrics of a campaign, computed from one b747sim HDF5 log (docs/log-format.md) and
the runner's record (exit code, wall time). docs/campaigns.md defines every column.

Groups are used when the log has them: /plant always, /control/reference/* (tracking errors
per flight phase) and /fdi/mode (classification, latency, false alarms) once the controllers
and the classifier log them. Columns a log cannot support are left empty (NaN), never guessed.
"""
import math
import re

import h5py
import numpy as np
import yaml

WINGS_LEVEL_DEG = 5.0       # |phi| below this ...
WINGS_LEVEL_HOLD_S = 10.0   # ... for this long counts as wings level again



class CoreSchemaLoader(yaml.SafeLoader):
    """YAML 1.2 core schema booleans (true/false only), as the b747sim reader: PyYAML's YAML 1.1
    default would read `intensity: off` as False."""


CoreSchemaLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
CoreSchemaLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|false)$"), list("tf"))

OUTCOMES = ("completed", "diverged", "envelope_exceeded", "interrupted", "failed", "not_run")


def outcome_of(status, message):
    """The outcome of a run from the log's root `status` and `message` attributes."""
    if status == "diverged" and "envelope" in message:
        return "envelope_exceeded"
    if status in ("completed", "diverged", "interrupted", "failed"):
        return status
    return "failed"


def reference_pairs(f):
    """(name, reference dataset, plant dataset) for each /control/reference/<x>_ref_<unit>
    whose plant signal /plant/<x>_<unit> exists."""
    pairs = []
    if "control/reference" not in f or "plant" not in f:
        return pairs
    for name, ref in f["control/reference"].items():
        if not isinstance(ref, h5py.Dataset) or "_ref" not in name:
            continue
        plant_name = name.replace("_ref", "", 1)
        if plant_name in f["plant"]:
            pairs.append((plant_name, ref, f["plant"][plant_name]))
    return sorted(pairs, key=lambda p: p[0])


def phase_bounds(scenario, end_time_s):
    """Flight phases: [0, t1), [t1, t2), ... split at the scenario's reference events."""
    times = sorted({float(e["t_s"]) for e in scenario.get("references") or []
                    if 0.0 < float(e["t_s"]) < end_time_s})
    edges = [0.0] + times + [max(end_time_s, 0.0) + 1e-9]
    return list(zip(edges[:-1], edges[1:]))


def held_at(t_ref, values, t):
    """A sampled-and-held signal (values on t_ref) at times t."""
    index = np.searchsorted(t_ref, t, side="right") - 1
    valid = index >= 0
    out = np.full(len(t), np.nan)
    out[valid] = values[index[valid]]
    return out


def wrap_deg(x):
    return (x + 180.0) % 360.0 - 180.0


def rms(x):
    x = x[np.isfinite(x)]
    return float(np.sqrt(np.mean(x * x))) if len(x) else math.nan


def wings_level_recovery_s(t, phi_deg, onset_s):
    """Seconds from the fault until |phi| < 5 deg holds for 10 s (0 when it never left);
    NaN when it never recovers within the log."""
    after = t >= onset_s
    t, level = t[after], np.abs(phi_deg[after]) < WINGS_LEVEL_DEG
    if len(t) == 0:
        return math.nan
    dt = np.median(np.diff(t)) if len(t) > 1 else 0.01
    hold = int(round(WINGS_LEVEL_HOLD_S / dt))
    if len(level) < hold:
        return math.nan
    # windows of `hold` samples that are all level: a running count of level samples
    counts = np.concatenate(([0], np.cumsum(level)))
    full = counts[hold:] - counts[:-hold] == hold
    first = np.argmax(full) if full.any() else -1
    return float(t[first] - onset_s) if first >= 0 else math.nan


def fdi_metrics(f, onset_s, has_fault):
    mode_ds, t = f["fdi/mode"], f["fdi/time_s"][:]
    mode = mode_ds[:]
    labels = [str(x) for x in mode_ds.attrs.get("labels", [])]

    def label(m):
        if m == -1:
            return "unanticipated"
        return labels[m] if 0 <= m < len(labels) else str(int(m))

    out = {"fdi_final_mode": label(int(mode[-1])) if len(mode) else ""}
    window_end = onset_s if has_fault else math.inf
    before = (t < window_end) & (mode != 0)
    out["fdi_false_alarm"] = bool(before.any())
    out["fdi_false_alarm_time_s"] = float(t[before][0]) if before.any() else math.nan
    if has_fault and len(mode):
        after = t >= onset_s
        detected = after & (mode != 0)
        out["fdi_detection_latency_s"] = float(t[detected][0] - onset_s) if detected.any() else math.nan
        # the classification settles when the mode takes its final value for good
        differs = np.nonzero(mode != mode[-1])[0]
        settle = t[differs[-1] + 1] if len(differs) else t[0]
        out["fdi_latency_s"] = float(max(settle - onset_s, 0.0)) if mode[-1] != 0 else math.nan
    else:
        out["fdi_detection_latency_s"] = math.nan
        out["fdi_latency_s"] = math.nan
    return out


def plant_metrics(f, onset_s, end_time_s):
    p = f["plant"]
    t, h, phi = p["time_s"][:], p["h_m"][:], p["phi_deg"][:]
    out = {}
    after = t >= onset_s
    if "control/reference/h_ref_m" in f:
        h_ref = held_at(f["control/time_s"][:], f["control/reference/h_ref_m"][:], t)
        loss = (h_ref - h)[after]
    else:
        start = np.argmax(after) if after.any() else 0
        loss = (h[start] - h)[after]
    loss = loss[np.isfinite(loss)]
    out["max_altitude_loss_m"] = float(max(loss.max(), 0.0)) if len(loss) else math.nan
    out["max_abs_phi_deg"] = float(np.nanmax(np.abs(phi[after]))) if after.any() else math.nan
    out["wings_level_recovery_s"] = wings_level_recovery_s(t, phi, onset_s)

    deviations, rates = [], []
    dt = np.diff(t)
    for name, ds in p["commands"].items():
        if ds.attrs.get("units") != "deg":
            continue  # engines and the gear are not surfaces
        cmd = ds[:]
        deviations.append(cmd - cmd[0])
        actual = p["surfaces"][name][:]
        if len(actual) > 1:
            rates.append(np.diff(actual) / dt)
    out["control_effort_rms_deg"] = rms(np.concatenate(deviations)) if deviations else math.nan
    out["surface_rate_rms_degps"] = rms(np.concatenate(rates)) if rates else math.nan
    return out


def tracking_metrics(f, phases, completed):
    """rms/max error of each referenced signal in each flight phase (<signal>_rms_err_p<k>,
    <signal>_max_err_p<k>), and the signed error the phase ends with (<signal>_end_err_p<k>:
    what is left of a manoeuvre when the next one is commanded; NaN for a phase the run did
    not fly to its end)."""
    out = {}
    pairs = reference_pairs(f)
    if not pairs:
        return out
    t_ctl = f["control/time_s"][:]
    t_plant = f["plant/time_s"][:]
    for name, ref_ds, plant_ds in pairs:
        actual = np.interp(t_ctl, t_plant, plant_ds[:])
        err = actual - ref_ds[:]
        if name.startswith("psi"):
            err = wrap_deg(err)
        for k, (a, b) in enumerate(phases, start=1):
            inside = (t_ctl >= a) & (t_ctl < b) & np.isfinite(err)
            e = err[inside]
            out[f"{name}_rms_err_p{k}"] = rms(e)
            out[f"{name}_max_err_p{k}"] = float(np.max(np.abs(e))) if len(e) else math.nan
            # every phase but the last ends at a reference event the run reached
            ended = len(e) > 0 and (k < len(phases) or completed)
            out[f"{name}_end_err_p{k}"] = float(e[-1]) if ended else math.nan
    return out


def altitude_minima(f, phases):
    """The lowest altitude in each flight phase, h_m_min_p<k> (a descent's undershoot is the
    target minus it), over what the run flew of the phase."""
    t, h = f["plant/time_s"][:], f["plant/h_m"][:]
    out = {}
    for k, (a, b) in enumerate(phases, start=1):
        inside = h[(t >= a) & (t < b)]
        out[f"h_m_min_p{k}"] = float(inside.min()) if len(inside) else math.nan
    return out


def fault_times(f):
    """Times of the `fault` events in /events (when the faults were applied)."""
    if "events/kind" not in f:
        return []
    kinds = f["events/kind"].asstr()[:]
    times = f["events/time_s"][:]
    return sorted(float(t) for t, k in zip(times, kinds) if k == "fault")


def scenario_facts(scenario):
    faults = scenario.get("faults") or []
    return {
        "fault_kind": "+".join(str(x["kind"]) for x in faults) if faults else "none",
        "fault_onset_s": float(min(x["t_s"] for x in faults)) if faults else math.nan,
        "controller": str((scenario.get("controller") or {}).get("kind", "")),
        "turbulence": str((scenario.get("turbulence") or {}).get("intensity", "")),
        "seed": int(scenario["seed"]) if "seed" in scenario else -1,
    }


def run_metrics(log_path, record):
    """All metrics of one run. `record` is the runner's {exit_code, wall_time_s, host} or None
    when the run never ended (never started, or killed with its runner)."""
    row = {"exit_code": record["exit_code"] if record else None,
           "wall_time_s": record["wall_time_s"] if record else math.nan}
    try:
        f = h5py.File(log_path, "r")
    except (OSError, FileNotFoundError):
        if record is None:
            row.update(outcome="not_run", message="never ran to its end (no log, no exit record)")
        else:
            row.update(outcome="failed", message="no readable log")
        return row
    with f:
        status = str(f.attrs.get("status", ""))
        message = str(f.attrs.get("message", ""))
        if not status:
            row.update(outcome="failed" if record else "interrupted",
                       message="log has no status: the process was killed before closing it")
        else:
            row.update(outcome=outcome_of(status, message), message=message)
        if "scenario" not in f.attrs or "plant/time_s" not in f:
            return row
        scenario = yaml.load(str(f.attrs["scenario"]), Loader=CoreSchemaLoader)
        facts = scenario_facts(scenario)
        row.update(facts)
        end_time_s = float(f.attrs.get("end_time_s", math.nan))
        row["end_time_s"] = end_time_s
        row["real_time_factor"] = end_time_s / row["wall_time_s"] if row["wall_time_s"] > 0 else math.nan
        if len(f["plant/time_s"]) < 2:
            return row
        has_fault = facts["fault_kind"] != "none"
        applied = fault_times(f)
        if applied:  # the tick the fault was applied at, not the requested time
            row["fault_onset_s"] = facts["fault_onset_s"] = applied[0]
        onset_s = facts["fault_onset_s"] if has_fault else 0.0
        row.update(plant_metrics(f, onset_s, end_time_s))
        if not has_fault:
            row["wings_level_recovery_s"] = math.nan  # nothing to recover from
        phases = phase_bounds(scenario, end_time_s)
        row.update(tracking_metrics(f, phases, row["outcome"] == "completed"))
        row.update(altitude_minima(f, phases))
        row["has_fdi"] = "fdi/mode" in f
        if row["has_fdi"]:
            row.update(fdi_metrics(f, onset_s, has_fault))
    return row
