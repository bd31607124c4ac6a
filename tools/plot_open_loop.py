#!/usr/bin/python3
"""Open-loop responses of the bare airframe (scenarios/open_loop/), drawn and measured.

    /usr/bin/python3 tools/plot_open_loop.py LOG.h5 -o DIR [--response KIND] [--lin LIN.h5]

KIND (default: the log's scenario name):
  elevator_doublet  elevators, q, α, θ, V_TAS, h; the phugoid period from V_TAS's extrema, the
                    short period (and phugoid) identified from q
  aileron_step      ailerons, p, φ, β, r; the Dutch roll period from β's extrema, the Dutch
                    roll, roll and spiral modes identified from β
  engine_out        engine EPR, β, r, φ, ψ, V_TAS; the Dutch roll from β
Writes DIR/<KIND>.png and prints one line per measured mode (tools/response_modes.py: period
from the extrema, or ω_n, ζ, τ from the poles Prony's method fits) and, with --lin (a
`b747sim linearize` file of the same trim), the linearised values beside it: CR-2144's mode
table and the same rigid-body block with the altitude state, which the flight has.
Reuses tools/plot_run.py's style, event marks and argument checks.
"""
import argparse
import math
import sys
from dataclasses import dataclass

import h5py
import matplotlib.pyplot as plt
import numpy as np

from b747log import RunLog
from plot_run import Figures, axis_label, has_plant_samples, keep_min_span, output_directory
from response_modes import damped_period_s, identified_poles, pairs_and_roots, peak_period_s

SIGNAL_TEXT = {
    "p_degps": "roll rate p", "q_degps": "pitch rate q", "r_degps": "yaw rate r",
    "phi_deg": "roll angle φ", "theta_deg": "pitch angle θ", "psi_deg": "heading ψ",
    "alpha_deg": "angle of attack α", "beta_deg": "sideslip β", "V_tas_mps": r"true airspeed $V_\mathrm{TAS}$",
    "h_m": "altitude h",
}
ELEVATORS = ["left_outer_elevator", "left_inner_elevator", "right_inner_elevator", "right_outer_elevator"]
AILERONS = ["left_outer_aileron", "left_inner_aileron", "right_inner_aileron", "right_outer_aileron"]
ENGINES = [f"engine_{i}" for i in range(1, 5)]


@dataclass
class Measurement:
    signal: str        # /plant dataset it is read from
    t_from_s: float    # window: after the input's last change (Prony), or where the oscillation is clean
    t_to_s: float      # math.inf: the end of the log
    order: int         # 0: the period from the extrema; n > 0: Prony with n poles
    modes: tuple       # what it measures: phugoid, short_period, dutch_roll (pairs), roll, spiral (roots)


@dataclass
class Response:
    title: str
    inputs: list        # /plant/surfaces members drawn in the first panel
    input_text: str
    panels: list        # (signal, zoom_s or None): a zoomed panel shows the first zoom_s seconds
    measurements: list


RESPONSES = {
    "elevator_doublet": Response(
        "elevator doublet", ELEVATORS, "elevators",
        [("q_degps", 30.0), ("alpha_deg", 30.0), ("theta_deg", None), ("V_tas_mps", None), ("h_m", None)],
        [Measurement("V_tas_mps", 15.0, math.inf, 0, ("phugoid",)),
         Measurement("q_degps", 9.3, math.inf, 5, ("short_period", "phugoid"))]),
    "aileron_step": Response(
        "aileron step", AILERONS, "ailerons",
        [("p_degps", None), ("phi_deg", None), ("beta_deg", None), ("r_degps", None)],
        [Measurement("beta_deg", 7.0, math.inf, 0, ("dutch_roll",)),
         Measurement("beta_deg", 5.3, math.inf, 4, ("dutch_roll", "roll", "spiral"))]),
    "engine_out": Response(
        "engine 1 failure", ENGINES, "engine pressure ratio",
        [("beta_deg", None), ("r_degps", None), ("phi_deg", None), ("psi_deg", None), ("V_tas_mps", None)],
        [Measurement("beta_deg", 7.0, 30.0, 0, ("dutch_roll",)),
         Measurement("beta_deg", 8.0, 30.0, 4, ("dutch_roll",))]),
}
PAIRS = ("short_period", "phugoid", "dutch_roll")


@dataclass
class Measured:
    mode: str
    how: str                # signal, method and window, for the printout
    signal: str
    period_s: float         # pairs
    wn_radps: float = math.nan   # Prony pairs
    zeta: float = math.nan       # Prony pairs
    tau_s: float = math.nan      # Prony roots


def measure(log, response):
    """What the log shows of each mode, and a message for each measurement the log is too short
    (or too quiet) for."""
    t = log["plant/time_s"]
    found, problems = [], []
    for m in response.measurements:
        y = log[f"plant/{m.signal}"]
        t_to = min(m.t_to_s, t[-1])
        window = f"{m.t_from_s:g}-{t_to:g} s"
        try:
            if m.order == 0:
                how = f"{m.signal}, extrema {window}"
                found.append(Measured(m.modes[0], how, m.signal, peak_period_s(t, y, m.t_from_s, t_to)))
                continue
            how = f"{m.signal}, Prony {m.order} poles {window}"
            pairs, roots = pairs_and_roots(identified_poles(t, y, m.t_from_s, t_to, m.order))
            wanted_pairs = sum(mode in PAIRS for mode in m.modes)
            if len(pairs) < wanted_pairs or len(roots) < len(m.modes) - wanted_pairs:
                raise ValueError(f"the fit found {len(pairs)} oscillatory pairs and {len(roots)} real poles "
                                 f"over {window}")
        except ValueError as e:
            problems.append(f"{', '.join(m.modes)} not measured from {m.signal}: {e}")
            continue
        for mode in m.modes:
            if mode in PAIRS:
                wn, zeta = pairs[0] if mode == "phugoid" else pairs[-1]
                found.append(Measured(mode, how, m.signal, damped_period_s(wn, zeta), wn, zeta))
            else:
                found.append(Measured(mode, how, m.signal, math.nan, tau_s=roots[0] if mode == "roll" else roots[-1]))
    return found, problems


RIGID_BODY = ["u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "phi_rad", "theta_rad"]


def linearised(lin_path):
    """{mode: (λ of the mode table, λ with the altitude state)} from a linearize file. The mode
    table is CR-2144's: the eigenvalues of the [u v w p q r φ θ] block of A. The flight also
    has the altitude–density coupling, so the same block with h_m added is the linear
    prediction of what the log shows (it moves the phugoid; the other modes barely)."""
    with h5py.File(lin_path, "r") as f:
        a = f["A"][()]
        names = list(f["state_names"].asstr()[()])
        table = {k: float(f[f"modes/{k}"][()]) for k in f["modes"]}
    block = [names.index(n) for n in RIGID_BODY]
    with_h = np.linalg.eigvals(a[np.ix_(block + [names.index("h_m")], block + [names.index("h_m")])])
    found = {}
    for mode in PAIRS + ("roll", "spiral"):
        if mode in PAIRS:
            wn, zeta = table[f"{mode}_wn_radps"], table[f"{mode}_zeta"]
            pole = complex(-zeta * wn, wn * math.sqrt(1.0 - zeta * zeta))
        else:
            pole = complex(-1.0 / table[f"{mode}_tau_s"], 0.0)
        found[mode] = (pole, with_h[np.argmin(np.abs(with_h - pole))])
    return found


def pole_text(mode, pole):
    if mode in PAIRS:
        wn = abs(pole)
        return f"wn {wn:.4f} zeta {-pole.real / wn:.4f} period {2 * math.pi / abs(pole.imag):.2f} s"
    return f"tau {-1.0 / pole.real:.3f} s"


def describe(found, lin):
    lines = []
    for m in found:
        if m.mode in PAIRS and math.isnan(m.wn_radps):
            text = f"{m.mode}: period {m.period_s:.2f} s"
        elif m.mode in PAIRS:
            text = f"{m.mode}: wn {m.wn_radps:.4f} zeta {m.zeta:.4f} period {m.period_s:.2f} s"
        else:
            text = f"{m.mode}: tau {m.tau_s:.3f} s"
        text += f" ({m.how})"
        if lin:
            table, with_h = lin[m.mode]
            text += f"; linearised {pole_text(m.mode, table)}, with altitude {pole_text(m.mode, with_h)}"
        lines.append(text)
    return lines


def panel_title(signal, found):
    """The signal's name, then one line per measurement read from it."""
    lines = {}
    for m in found:
        if m.signal != signal:
            continue
        name = m.mode.replace("_", " ")
        if m.mode not in PAIRS:
            note = f"{name} τ {m.tau_s:.2f} s"
        elif math.isnan(m.wn_radps):
            note = f"{name} period {m.period_s:.1f} s (extrema)"
        else:
            note = f"{name} ω$_n$ {m.wn_radps:.3f}, ζ {m.zeta:.3f}"
        lines.setdefault(m.how, []).append(note)
    return "\n".join([SIGNAL_TEXT[signal]] + ["; ".join(notes) for notes in lines.values()])


def draw(log, response, found, out_dir, stem, dpi):
    figures = Figures(log, None, out_dir, "png", dpi)
    t = figures.t
    n = 1 + len(response.panels)
    rows = (n + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(12, 2.3 + 2.3 * rows), layout="constrained", squeeze=False)
    panels = list(axes.flat)
    ax = panels[0]
    for name in response.inputs:
        ax.plot(t, log[f"plant/surfaces/{name}"], linewidth=1.1, label=name.replace("_", " "))
    ax.set_ylabel(axis_label(response.input_text, log.units(f"plant/surfaces/{response.inputs[0]}")))
    ax.set_title(f"input: {response.input_text}")
    ax.legend(loc="best", ncol=2)
    keep_min_span(ax, 0.05 if response.inputs == ENGINES else 1.0)
    for ax, (signal, _) in zip(panels[1:], response.panels):
        ax.plot(t, log[f"plant/{signal}"], color="tab:blue", linewidth=1.2)
        ax.set_ylabel(axis_label(SIGNAL_TEXT[signal], log.units(f"plant/{signal}")))
        keep_min_span(ax, 1.0)
        ax.set_title(panel_title(signal, found), fontsize=10)
    for ax, panel in zip(panels, [(None, None)] + response.panels):
        figures.mark_events(ax, legend=ax is panels[0])
        zoom_s = panel[1]
        ax.set_xlim(t[0], min(t[-1], zoom_s) if zoom_s else t[-1])
        ax.set_xlabel("time [s]" + (" (first seconds)" if zoom_s else ""))
    for ax in panels[n:]:
        ax.set_visible(False)
    figures.title(fig, f"open loop, {response.title}")
    figures.save(fig, stem)
    return figures.written[-1]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", help="b747sim HDF5 log of an open-loop scenario")
    parser.add_argument("-o", "--output", required=True, help="directory for the figure (created)")
    parser.add_argument("--response", choices=sorted(RESPONSES), help="default: the log's scenario name")
    parser.add_argument("--lin", help="b747sim linearize file of the same trim: print the modal values beside")
    parser.add_argument("--dpi", type=int, default=100, help="raster resolution (default 100)")
    args = parser.parse_args(argv)
    out = output_directory(parser, [args.log] + ([args.lin] if args.lin else []), args.output)
    with RunLog(args.log) as log:
        kind = args.response or log.name
        if kind not in RESPONSES:
            parser.error(f"{args.log} is scenario '{log.name}': say which response it is with --response")
        if not has_plant_samples(log, "plot_open_loop"):
            return 1
        response = RESPONSES[kind]
        found, problems = measure(log, response)
        path = draw(log, response, found, out, kind, args.dpi)
    print(path)
    for line in describe(found, linearised(args.lin) if args.lin else None):
        print(line)
    for line in problems:
        print(f"plot_open_loop: {line}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
