"""Reading a b747sim HDF5 run log (docs/log-format.md) for the plotting and replay tools.

Only what the tools share: the groups a log may or may not have, the events table, and the
flat-Earth placement of the north/east track on the globe (the same formula as the C++
FlightGear stream, app/src/fgfs_frame.cpp, so replay and live view agree).
"""
import math
from dataclasses import dataclass

import h5py
import numpy as np

# Amsterdam Schiphol (EHAM aerodrome reference point): the origin of x_north = y_east = 0
# unless told otherwise. Keep equal to GeoOrigin in app/include/app/fgfs_live.h.
DEFAULT_ORIGIN_LAT_DEG = 52.308601
DEFAULT_ORIGIN_LON_DEG = 4.763889

_WGS84_A_M = 6378137.0
_WGS84_F = 1.0 / 298.257223563


def flat_earth_degrees(x_north_m, y_east_m, lat0_deg=DEFAULT_ORIGIN_LAT_DEG):
    """Latitude and longitude offsets (degrees) of north/east displacements from an origin at
    latitude lat0, with the WGS-84 radii of curvature there."""
    e2 = _WGS84_F * (2.0 - _WGS84_F)
    s = math.sin(math.radians(lat0_deg))
    w = 1.0 - e2 * s * s
    meridian_m = _WGS84_A_M * (1.0 - e2) / (w * math.sqrt(w))
    prime_vertical_m = _WGS84_A_M / math.sqrt(w)
    dlat = np.degrees(np.asarray(x_north_m) / meridian_m)
    dlon = np.degrees(np.asarray(y_east_m) / (prime_vertical_m * math.cos(math.radians(lat0_deg))))
    return dlat, dlon


def parse_origin(text):
    """'LAT,LON' in degrees -> (lat, lon); raises ValueError with a readable message."""
    try:
        lat_text, lon_text = text.split(",")
        lat, lon = float(lat_text), float(lon_text)
    except ValueError:
        raise ValueError(f"origin '{text}': expected LAT,LON in degrees, e.g. 52.3086,4.7639") from None
    if not (-89.0 <= lat <= 89.0 and -180.0 <= lon <= 180.0):
        raise ValueError(f"origin '{text}': latitude must be in [-89, 89], longitude in [-180, 180]")
    return lat, lon


@dataclass
class Event:
    time_s: float
    kind: str
    text: str


def _str(value):
    return value.decode("utf-8") if isinstance(value, bytes) else str(value)


class RunLog:
    """A read-only view of one log. Datasets are read on demand and returned as numpy arrays."""

    def __init__(self, path):
        self.path = str(path)
        self.file = h5py.File(self.path, "r")

    def close(self):
        self.file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def has(self, path):
        return path in self.file

    def __getitem__(self, path):
        return self.file[path][()]

    def attr(self, key, default=""):
        value = self.file.attrs.get(key, default)
        return _str(value) if isinstance(value, (bytes, str)) else value

    @property
    def name(self):
        return self.attr("scenario_name") or self.path

    @property
    def status(self):
        return self.attr("status", "unknown")

    def units(self, path):
        return _str(self.file[path].attrs.get("units", ""))

    def datasets(self, group):
        """Every dataset under a group, as paths relative to it (subgroups included), in the
        order HDF5 lists them (creation order when tracked, else by name)."""
        found = []
        if group not in self.file:
            return found
        self.file[group].visititems(
            lambda name, obj: found.append(name) if isinstance(obj, h5py.Dataset) else None)
        return found

    def events(self):
        if "events/time_s" not in self.file:
            return []
        times = self.file["events/time_s"][()]
        kinds = self.file["events/kind"].asstr()[()] if "events/kind" in self.file else [""] * len(times)
        texts = self.file["events/text"].asstr()[()] if "events/text" in self.file else [""] * len(times)
        return [Event(float(t), str(k), str(x)) for t, k, x in zip(times, kinds, texts)]


def labels_of(dataset):
    """The `labels` attribute of an enumerated int dataset (e.g. /fdi/mode), as a list of str."""
    labels = dataset.attrs.get("labels")
    if labels is None:
        return None
    return [_str(s) for s in np.atleast_1d(labels)]
