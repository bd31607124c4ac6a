#!/usr/bin/python3
"""Draws the paper's figures (Hallouzi & Verhaegen 2008, Figs. 2-10) from a b747sim run log.

    /usr/bin/python3 tools/plot_run.py LOG.h5 [--baseline LOG2.h5] -o DIR [--format png]

Writes into DIR:
  attitude_speed   phi, theta, V_TAS, beta with their references dashed (Figs. 2, 5, 8)
  trajectory       alpha, psi, h and the ground track; --baseline overlaid in grey (Figs. 3, 6, 9)
  controls         surface deflections and engine EPR (Figs. 4, 7, 10)
  classifier       model weights and the fault mode, when the log has /fdi
  controller[_N]   the other /control signals (SPC health, QP status), when present
Fault onsets (red) and every other event, e.g. declarations (purple), from /events are marked
on every time axis. Needs only numpy, h5py and matplotlib (Debian's /usr/bin/python3).
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from b747log import RunLog, labels_of  # noqa: E402

BASELINE_GREY = "0.65"
REFERENCE_STYLE = dict(color="k", linestyle="--", linewidth=1.1, drawstyle="steps-post")
FAULT_COLOR = "tab:red"
EVENT_COLOR = "tab:purple"
PANELS_PER_PAGE = 8

plt.rcParams.update({
    "figure.dpi": 100, "axes.grid": True, "grid.alpha": 0.3, "axes.titlesize": 11,
    "axes.labelsize": 10, "legend.fontsize": 8, "xtick.labelsize": 9, "ytick.labelsize": 9,
})


def keep_min_span(ax, min_span):
    """A signal that barely moves (open loop, a locked surface) gets a y range of at least
    min_span around its value, instead of an axis labelled in 1e-14 steps."""
    ax.ticklabel_format(axis="y", useOffset=False, style="plain")
    values = [np.asarray(line.get_ydata(), dtype=float) for line in ax.get_lines()
              if line.get_transform() == ax.transData]  # not the event lines (axes coordinates)
    values = np.concatenate([v[np.isfinite(v)] for v in values]) if values else np.array([])
    if values.size == 0:
        return
    low, high = values.min(), values.max()
    if high - low < min_span:
        middle = 0.5 * (low + high)
        ax.set_ylim(middle - 0.5 * min_span, middle + 0.5 * min_span)


def axis_label(text, units):
    return text if units in ("", "1") else f"{text} [{units}]"


class Figures:
    def __init__(self, log, baseline, out_dir, fmt, dpi):
        self.log, self.baseline = log, baseline
        self.out_dir, self.fmt, self.dpi = pathlib.Path(out_dir), fmt, dpi
        self.events = log.events()
        self.t = log["plant/time_s"]
        self.written = []

    # -- shared pieces ---------------------------------------------------------------------
    def title(self, fig, what, with_baseline=False):
        text = f"{self.log.name}: {what}  (run {self.log.status}"
        if with_baseline and self.baseline is not None:
            text += f"; grey: {self.baseline.name}"
        fig.suptitle(text + ")", fontsize=12)

    def mark_events(self, ax, legend=False):
        seen = set()
        for e in self.events:
            fault = e.kind == "fault"
            label = "fault onset" if fault else f"{e.kind}"
            ax.axvline(e.time_s, color=FAULT_COLOR if fault else EVENT_COLOR,
                       linestyle="-" if fault else ":", linewidth=1.2, alpha=0.8,
                       label=label if legend and label not in seen else None)
            seen.add(label)

    def time_axes(self, axes):
        axes = list(axes)
        for ax in axes:
            ax.set_xlim(self.t[0], self.t[-1])
        for ax in axes:
            if ax.get_subplotspec().is_last_row():
                ax.set_xlabel("time [s]")

    def reference(self, name):
        path = f"control/reference/{name}"
        if not (self.log.has(path) and self.log.has("control/time_s")):
            return None
        return self.log["control/time_s"], self.log[path]

    def save(self, fig, stem):
        path = self.out_dir / f"{stem}.{self.fmt}"
        fig.savefig(path, dpi=self.dpi)
        plt.close(fig)
        self.written.append(path)

    # -- Figs. 2, 5, 8 ---------------------------------------------------------------------
    def attitude_speed(self):
        panels = [("phi_deg", "phi_ref_deg", "roll angle φ"), ("theta_deg", "theta_ref_deg", "pitch angle θ"),
                  ("V_tas_mps", "V_tas_ref_mps", r"true airspeed $V_\mathrm{TAS}$"), ("beta_deg", "beta_ref_deg", "sideslip β")]
        fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), sharex=True, layout="constrained")
        for ax, (name, ref, text) in zip(axes.flat, panels):
            ax.plot(self.t, self.log[f"plant/{name}"], color="tab:blue", linewidth=1.2, label="flown")
            r = self.reference(ref)
            if r is not None:
                ax.plot(*r, **REFERENCE_STYLE, label="reference")
            self.mark_events(ax, legend=ax is axes.flat[0])
            ax.set_ylabel(axis_label(text, self.log.units(f"plant/{name}")))
            keep_min_span(ax, 1.0)
        axes.flat[0].legend(loc="best")
        self.time_axes(axes.flat)
        self.title(fig, "attitude and airspeed")
        self.save(fig, "attitude_speed")

    # -- Figs. 3, 6, 9 ---------------------------------------------------------------------
    def trajectory(self):
        fig, axes = plt.subplots(2, 2, figsize=(12, 8.5), layout="constrained")
        time_panels = [("alpha_deg", None, "angle of attack α"), ("psi_deg", "psi_ref_deg", "yaw angle ψ"),
                       ("h_m", "h_ref_m", "altitude h")]
        for ax, (name, ref, text) in zip([axes[0, 0], axes[0, 1], axes[1, 0]], time_panels):
            if self.baseline is not None:
                ax.plot(self.baseline["plant/time_s"], self.baseline[f"plant/{name}"], color=BASELINE_GREY,
                        linewidth=1.6, label="baseline")
            ax.plot(self.t, self.log[f"plant/{name}"], color="tab:blue", linewidth=1.2, label="flown")
            r = self.reference(ref) if ref else None
            if r is not None:
                ax.plot(*r, **REFERENCE_STYLE, label="reference")
            self.mark_events(ax, legend=ax is axes[0, 0])
            ax.set_ylabel(axis_label(text, self.log.units(f"plant/{name}")))
            keep_min_span(ax, 1.0)
            ax.set_xlim(self.t[0], self.t[-1])
            ax.set_xlabel("time [s]")
        axes[0, 0].legend(loc="best")
        self.ground_track(axes[1, 1])
        self.title(fig, "trajectory", with_baseline=True)
        self.save(fig, "trajectory")

    def ground_track(self, ax):
        if self.baseline is not None:
            ax.plot(self.baseline["plant/y_east_m"] / 1e3, self.baseline["plant/x_north_m"] / 1e3,
                    color=BASELINE_GREY, linewidth=1.6, label="baseline")
        east_km, north_km = self.log["plant/y_east_m"] / 1e3, self.log["plant/x_north_m"] / 1e3
        ax.plot(east_km, north_km, color="tab:blue", linewidth=1.2, label="flown")
        ax.plot(east_km[0], north_km[0], "o", color="tab:green", label="start")
        ax.plot(east_km[-1], north_km[-1], "s", color="tab:blue", label="end")
        for e in self.events:
            if self.t[0] <= e.time_s <= self.t[-1]:
                fault = e.kind == "fault"
                ax.plot(np.interp(e.time_s, self.t, east_km), np.interp(e.time_s, self.t, north_km),
                        "x" if fault else "+", color=FAULT_COLOR if fault else EVENT_COLOR, markersize=9,
                        markeredgewidth=2)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("east [km]")
        ax.set_ylabel("north [km]")
        ax.set_title("ground track")
        ax.legend(loc="best")

    # -- Figs. 4, 7, 10 --------------------------------------------------------------------
    def controls(self):
        groups = [
            ("ailerons", [("right_inner_aileron", "RI"), ("left_inner_aileron", "LI"),
                          ("right_outer_aileron", "RO"), ("left_outer_aileron", "LO")]),
            ("spoilers", [(f"spoiler_{i:02d}", f"{i}") for i in range(1, 13)]),
            ("elevators", [("right_inner_elevator", "RI"), ("left_inner_elevator", "LI"),
                           ("right_outer_elevator", "RO"), ("left_outer_elevator", "LO")]),
            ("stabilizer", [("stabilizer", "stabilizer")]),
            ("rudders", [("upper_rudder", "upper"), ("lower_rudder", "lower")]),
            ("engines", [(f"engine_{i}", f"{i}") for i in range(1, 5)]),
        ]
        fig, axes = plt.subplots(3, 2, figsize=(12, 9.5), sharex=True, layout="constrained")
        for ax, (title, members) in zip(axes.flat, groups):
            cmap = plt.get_cmap("tab20" if len(members) > 10 else "tab10")
            for i, (name, label) in enumerate(members):
                ax.plot(self.t, self.log[f"plant/surfaces/{name}"], color=cmap(i), linewidth=1.1, label=label)
            self.mark_events(ax)
            units = self.log.units(f"plant/surfaces/{members[0][0]}")
            engines = title == "engines"
            ax.set_ylabel("EPR" if engines else axis_label("deflection", units))
            ax.set_title("engine pressure ratio" if engines else title)
            keep_min_span(ax, 0.05 if engines else 1.0)
            if len(members) > 1:
                ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), ncol=2 if len(members) > 6 else 1,
                          columnspacing=0.8, handlelength=1.2, borderaxespad=0.3)
        self.time_axes(axes.flat)
        self.title(fig, "actuator deflections and engine EPR")
        self.save(fig, "controls")

    # -- classifier and controller (present once the closed loop writes them) ---------------
    def classifier(self):
        if not self.log.has("fdi/time_s"):
            return
        t = self.log["fdi/time_s"]
        weights = [p for p in self.log.datasets("fdi") if p.startswith("weights/")]
        if self.log.has("fdi/mode"):  # the classifier's own model order, nominal first
            order = labels_of(self.log.file["fdi/mode"]) or []
            rank = {f"weights/{m}": i for i, m in enumerate(order)}
            weights.sort(key=lambda p: rank.get(p, len(rank)))
        others = [p for p in self.log.datasets("fdi")
                  if p != "time_s" and p != "mode" and not p.startswith("weights/")]
        rows = int(bool(weights)) + int(self.log.has("fdi/mode")) + len(others)
        if rows == 0:
            return
        fig, axes = plt.subplots(rows, 1, figsize=(12, 2.6 + 2.4 * rows), sharex=True, layout="constrained",
                                 squeeze=False)
        axes = list(axes[:, 0])
        row = 0
        if weights:
            ax = axes[row]
            row += 1
            cmap = plt.get_cmap("tab10" if len(weights) <= 10 else "tab20")
            for i, p in enumerate(weights):
                ax.plot(t, self.log[f"fdi/{p}"], color=cmap(i % cmap.N), linewidth=1.3,
                        label=p.removeprefix("weights/"))
            ax.set_ylim(-0.05, 1.05)
            ax.set_ylabel("model weight")
            ax.set_title("classifier model weights")
            ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
            self.mark_events(ax)
        if self.log.has("fdi/mode"):
            ax = axes[row]
            row += 1
            self.enum_panel(ax, t, self.log.file["fdi/mode"], "fault mode", fallback={-1: "unanticipated"})
            ax.set_title("classified fault mode")
            self.mark_events(ax, legend=True)
            ax.legend(loc="upper left")
        for p in others:
            self.signal_panel(axes[row], t, "fdi", p)
            row += 1
        for ax in axes:
            ax.set_xlim(self.t[0], self.t[-1])
        axes[-1].set_xlabel("time [s]")
        self.title(fig, "fault classifier")
        self.save(fig, "classifier")

    def controller(self):
        if not self.log.has("control/time_s"):
            return
        t = self.log["control/time_s"]
        signals = [p for p in self.log.datasets("control") if p != "time_s" and not p.startswith("reference/")]
        pages = [signals[i:i + PANELS_PER_PAGE] for i in range(0, len(signals), PANELS_PER_PAGE)]
        for n, page in enumerate(pages):
            rows = (len(page) + 1) // 2
            fig, axes = plt.subplots(rows, 2, figsize=(12, 1.0 + 2.3 * rows), sharex=True, layout="constrained",
                                     squeeze=False)
            for i, (ax, p) in enumerate(zip(axes.flat, page)):
                self.signal_panel(ax, t, "control", p, legend=i == 0)
            if self.events:
                axes[0, 0].legend(loc="best")
            for ax in list(axes.flat)[len(page):]:
                ax.set_visible(False)
            for ax in axes.flat:
                ax.set_xlim(self.t[0], self.t[-1])
            for ax in axes[-1, :]:
                ax.set_xlabel("time [s]")
            if len(page) % 2 == 1 and rows > 1:
                axes[-2, 1].xaxis.set_tick_params(labelbottom=True)
                axes[-2, 1].set_xlabel("time [s]")
            suffix = f" ({n + 1}/{len(pages)})" if len(pages) > 1 else ""
            self.title(fig, "controller health" + suffix)
            self.save(fig, "controller" if n == 0 else f"controller_{n + 1}")

    def signal_panel(self, ax, t, group, p, legend=False):
        dataset = self.log.file[f"{group}/{p}"]
        if np.issubdtype(dataset.dtype, np.integer):
            self.enum_panel(ax, t, dataset, p)
        else:
            y = dataset[()]
            ax.plot(t, y, color="tab:blue", linewidth=1.1)
            finite = y[np.isfinite(y)]
            if finite.size and finite.min() > 0 and finite.max() / finite.min() > 100:
                ax.set_yscale("log")  # condition numbers and ratios span decades
            ax.set_ylabel(axis_label(p.split("/")[-1], self.log.units(f"{group}/{p}")))
        ax.set_title(f"/{group}/{p}", fontsize=9)
        self.mark_events(ax, legend=legend)

    def enum_panel(self, ax, t, dataset, text, fallback=None):
        """An int signal as steps; its `labels` (index k) or `enum` ("0=a,1=b") attribute names
        the levels on the y axis."""
        y = dataset[()].astype(np.int64)
        names = dict(fallback or {})
        labels = labels_of(dataset)
        if labels:
            names.update(enumerate(labels))
        enum = dataset.attrs.get("enum")
        if enum is not None:
            for item in (enum.decode() if isinstance(enum, bytes) else str(enum)).split(","):
                key, _, value = item.partition("=")
                if key.strip().lstrip("-").isdigit():
                    names[int(key)] = value.strip()
        valid = y > np.iinfo(np.int32).min  # INT32_MIN marks a sample the run did not set
        ax.step(t[valid], y[valid], where="post", color="tab:blue", linewidth=1.4)
        levels = sorted(set(names) | set(np.unique(y[valid]).tolist()))
        ax.set_yticks(levels, [names.get(v, str(v)) for v in levels])
        ax.set_ylim(min(levels) - 0.5, max(levels) + 0.5)
        ax.set_ylabel(text if not names else "")


def output_directory(parser, logs, output):
    """The output directory, created, once every input log exists (a missing one is a usage
    error: exit 2)."""
    for path in logs:
        if not pathlib.Path(path).is_file():
            parser.error(f"no such log: {path}")
    out = pathlib.Path(output)
    out.mkdir(parents=True, exist_ok=True)
    return out


def has_plant_samples(log, tool):
    """False, with a message on stderr, for a log with nothing to draw."""
    if log.has("plant/time_s") and log["plant/time_s"].size >= 2:
        return True
    print(f"{tool}: {log.path} has no /plant samples to draw", file=sys.stderr)
    return False


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", help="b747sim HDF5 log")
    parser.add_argument("--baseline", help="a second log drawn in grey on the trajectory figure")
    parser.add_argument("-o", "--output", required=True, help="directory for the figures (created)")
    parser.add_argument("--format", default="png", choices=["png", "pdf", "svg"], help="default: png")
    parser.add_argument("--dpi", type=int, default=110, help="raster resolution (default 110)")
    args = parser.parse_args(argv)
    out = output_directory(parser, [args.log] + ([args.baseline] if args.baseline else []), args.output)
    with RunLog(args.log) as log:
        if not has_plant_samples(log, "plot_run"):
            return 1
        baseline = RunLog(args.baseline) if args.baseline else None
        try:
            figures = Figures(log, baseline, out, args.format, args.dpi)
            figures.attitude_speed()
            figures.trajectory()
            figures.controls()
            figures.classifier()
            figures.controller()
        finally:
            if baseline is not None:
                baseline.close()
    for path in figures.written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
