#!/usr/bin/python3
"""Writes a b747sim run log as a Tacview ACMI 2.2 text file, for replay in Tacview.

    /usr/bin/python3 tools/to_tacview.py LOG.h5 [-o FILE.acmi] [--rate HZ] [--origin LAT,LON]

The track x_north/y_east (metres from the start) is placed on the globe around --origin with a
flat-Earth approximation (WGS-84 radii of curvature at the origin; under 1 m of error over the
paper's 30 km). The default origin is Amsterdam Schiphol, 52.308601 N 4.763889 E, the same as
the FlightGear live stream. Frames are written at --rate (default 10 Hz) from the 100 Hz /plant
group; the log's events (fault onsets, declarations) become Tacview bookmarks.
"""
import argparse
import pathlib
import sys

import numpy as np

from b747log import DEFAULT_ORIGIN_LAT_DEG, DEFAULT_ORIGIN_LON_DEG, RunLog, flat_earth_degrees, parse_origin

OBJECT_ID = "747"  # hexadecimal, as Tacview requires
# Noon UTC on the summer solstice of 2008, the paper's year: the FlightGear stream's clock too.
DEFAULT_REFERENCE_TIME = "2008-06-21T12:00:00Z"


def frame_indices(t, rate_hz):
    """Samples nearest to the multiples of 1/rate_hz, first and last sample always included."""
    if rate_hz <= 0:
        raise ValueError("the rate must be > 0")
    wanted = np.arange(t[0], t[-1], 1.0 / rate_hz)
    idx = np.unique(np.clip(np.searchsorted(t, wanted - 1e-9), 0, len(t) - 1))
    return np.unique(np.append(idx, len(t) - 1))


def escape(text):
    """Property values end at a comma or a newline; Tacview reads '\\,' and '\\' + newline."""
    return str(text).replace("\\", "\\\\").replace(",", "\\,").replace("\n", " ")


def acmi_lines(log, rate_hz, origin, reference_time, name):
    t = log["plant/time_s"]
    dlat, dlon = flat_earth_degrees(log["plant/x_north_m"], log["plant/y_east_m"], origin[0])
    dlat, dlon = dlat + 0.0, dlon + 0.0  # no "-0.0000000" at the origin
    h = log["plant/h_m"]
    roll, pitch = log["plant/phi_deg"], log["plant/theta_deg"]
    yaw = np.mod(log["plant/psi_deg"], 360.0)
    tas, aoa, aos = log["plant/V_tas_mps"], log["plant/alpha_deg"], log["plant/beta_deg"]
    mach = log["plant/mach"] if log.has("plant/mach") else None

    yield "FileType=text/acmi/tacview"
    yield "FileVersion=2.2"
    yield f"0,ReferenceTime={reference_time}"
    yield f"0,ReferenceLongitude={origin[1]:.6f}"
    yield f"0,ReferenceLatitude={origin[0]:.6f}"
    yield f"0,Title={escape(log.name)}"
    yield f"0,DataSource={escape(('b747sim ' + str(log.attr('version', ''))).strip())}"
    yield f"0,Comments={escape(f'run status: {log.status}; log: {pathlib.Path(log.path).name}')}"

    events = sorted(log.events(), key=lambda e: e.time_s)
    next_event = 0
    for n, i in enumerate(frame_indices(t, rate_hz)):
        yield f"#{t[i]:.2f}"
        # events up to this frame, so a bookmark sits on the frame where its effect shows
        while next_event < len(events) and events[next_event].time_s <= t[i] + 1e-9:
            e = events[next_event]
            yield f"0,Event=Bookmark|{escape(e.kind)}: {escape(e.text)}"
            next_event += 1
        line = (f"{OBJECT_ID},T={dlon[i]:.7f}|{dlat[i]:.7f}|{h[i]:.2f}|{roll[i]:.2f}|{pitch[i]:.2f}|{yaw[i]:.2f}"
                f",TAS={tas[i]:.2f},AOA={aoa[i]:.2f},AOS={aos[i]:.2f},AGL={h[i]:.2f}")
        if mach is not None:
            line += f",Mach={mach[i]:.4f}"
        if n == 0:
            line += f",Type=Air+FixedWing,Name={escape(name)},CallSign={escape(log.name)},Color=Blue"
        yield line
    for e in events[next_event:]:  # after the last sample (e.g. at the very end of the run)
        yield f"#{e.time_s:.2f}"
        yield f"0,Event=Bookmark|{escape(e.kind)}: {escape(e.text)}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", help="b747sim HDF5 log")
    parser.add_argument("-o", "--output", help="ACMI file to write (default: LOG with .acmi)")
    parser.add_argument("--rate", type=float, default=10.0, help="frames per second (default 10)")
    parser.add_argument("--origin", default=f"{DEFAULT_ORIGIN_LAT_DEG},{DEFAULT_ORIGIN_LON_DEG}",
                        help="LAT,LON in degrees of the track's start (default: Amsterdam Schiphol, "
                             f"{DEFAULT_ORIGIN_LAT_DEG},{DEFAULT_ORIGIN_LON_DEG})")
    parser.add_argument("--reference-time", default=DEFAULT_REFERENCE_TIME,
                        help=f"UTC time of t = 0, ISO 8601 (default {DEFAULT_REFERENCE_TIME})")
    parser.add_argument("--name", default="B-747-200", help="aircraft name shown by Tacview")
    args = parser.parse_args(argv)
    if not pathlib.Path(args.log).is_file():
        parser.error(f"no such log: {args.log}")
    if not args.rate > 0:
        parser.error("--rate must be > 0")
    try:
        origin = parse_origin(args.origin)
    except ValueError as e:
        parser.error(str(e))
    output = pathlib.Path(args.output) if args.output else pathlib.Path(args.log).with_suffix(".acmi")
    with RunLog(args.log) as log:
        if not log.has("plant/time_s") or log["plant/time_s"].size == 0:
            print(f"to_tacview: {args.log} has no /plant samples", file=sys.stderr)
            return 1
        with open(output, "w", encoding="utf-8", newline="\n") as f:
            for line in acmi_lines(log, args.rate, origin, args.reference_time, args.name):
                f.write(line + "\n")
    print(output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
