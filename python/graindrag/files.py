"""Readers for graindrag's files: a replica result, a bed, a checkpoint's summary, a sweep's results table.

Every array comes back in SI units as numpy arrays; `units` maps each name to its unit as the file states it.
Fields are indexed [y][x] (row y upwards, column x along the drag), profiles by the bin of phi (0 at the
leading point, counter-clockwise, in [-pi, pi)). docs/results.md documents every group and attribute.
"""
import csv
import os
from dataclasses import dataclass, field

import h5py
import numpy as np


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _units(node):
    """A node's units: its `units` attribute, either one unit or a list of "name: unit" strings."""
    u = node.attrs.get("units")
    if u is None:
        return {}
    if isinstance(u, (bytes, str)):
        return {"": _text(u)}
    out = {}
    for item in u:
        name, _, unit = _text(item).partition(": ")
        out[name] = unit
    return out


def _config(root):
    """The resolved config stored in a file, as a dict of dotted keys (TOML parsed by tomllib)."""
    import tomllib
    data = tomllib.loads(_text(root["config"][()]))
    flat = {}

    def walk(prefix, d):
        for k, v in d.items():
            key = f"{prefix}{k}"
            if isinstance(v, dict):
                walk(key + ".", v)
            else:
                flat[key] = v
    walk("", data)
    return flat


@dataclass
class Snapshot:
    """One frame: every grain's position, velocity and radius (grains in the order of their id)."""
    time: float
    step: int
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    radius: np.ndarray


@dataclass
class Replica:
    """A replica's result file (graindrag run): summary, settling, time series, profiles, fields, snapshots."""
    path: str
    summary: dict
    settle: dict
    timeseries: dict
    profiles: dict
    fields: dict
    snapshots: list
    config: dict
    provenance: dict
    units: dict = field(default_factory=dict)

    @property
    def shape(self):
        return self.config.get("intruder.shape", "circle")

    @property
    def intruder_radius(self):
        return 0.5 * self.config.get("intruder.diameter", 0.0254)

    def intruder_at(self, time):
        """The intruder centre (x, y) in m at drag time `time`: it starts at intruder.start_x and moves at V."""
        return (self.config.get("intruder.start_x", 0.0381) + self.summary["speed"] * time,
                self.summary["intruder_height"])

    def window(self):
        """The averaging window as intruder displacements (m)."""
        return self.summary["window_start"], self.summary["window_end"]


def load_replica(path):
    """Reads a replica result (graindrag run --out PATH)."""
    with h5py.File(path, "r") as f:
        s = f["summary"].attrs
        summary = {k: (_text(v) if isinstance(v, bytes) else (v.item() if hasattr(v, "item") else v))
                   for k, v in s.items() if k != "units"}
        settle = {k: (v.item() if hasattr(v, "item") else v) for k, v in f["settle"].attrs.items() if k != "units"}
        units = {k: u for k, u in _units(f["summary"]).items()}
        ts = {k: f["timeseries"][k][:] for k in f["timeseries"]}
        for k in f["timeseries"]:
            units[f"timeseries/{k}"] = _text(f["timeseries"][k].attrs.get("units", b""))
        profiles = {k: f["profiles"][k][:] for k in f["profiles"]} if "profiles" in f else {}
        fields = {k: f["fields"][k][:] for k in f["fields"]} if "fields" in f else {}
        if "fields" in f:
            fields["frames"] = int(f["fields"].attrs.get("frames", 0))
        snaps = []
        if "particles/all/position" in f:
            pos = f["particles/all/position/value"][:]
            vel = f["particles/all/velocity/value"][:]
            rad = f["particles/all/radius/value"][:]
            times = f["particles/all/position/time"][:]
            steps = f["particles/all/position/step"][:]
            for k in range(len(times)):
                snaps.append(Snapshot(float(times[k]), int(steps[k]), pos[k, :, 0], pos[k, :, 1], vel[k, :, 0],
                                      vel[k, :, 1], rad[k]))
        prov = {k: _text(v) if isinstance(v, bytes) else v for k, v in f["provenance"].attrs.items()}
        return Replica(path, summary, settle, ts, profiles, fields, snaps, _config(f), prov, units)


@dataclass
class Bed:
    """A settled bed (graindrag settle): the grains, the held intruder, the settling report."""
    path: str
    grains: dict
    intruder: dict
    settle: dict
    config: dict


def load_bed(path):
    with h5py.File(path, "r") as f:
        g = {k: f["bed/grains"][k][:] for k in f["bed/grains"]}
        intruder = {k: (_text(v) if isinstance(v, bytes) else v.item() if hasattr(v, "item") else v)
                    for k, v in f["bed/intruder"].attrs.items() if k != "units"}
        for k in f["bed/intruder"]:
            intruder[k] = f["bed/intruder"][k][()]
        settle = {k: (v.item() if hasattr(v, "item") else v) for k, v in f["settle"].attrs.items() if k != "units"}
        return Bed(path, g, intruder, settle, _config(f))


def checkpoint_summary(path):
    """Where a checkpoint stands: phase (0 settle, 1 drag), time, steps, grains and how many are awake."""
    with h5py.File(path, "r") as f:
        c = f["checkpoint"]
        out = {"phase": ["settle", "drag", "done"][int(c.attrs["phase"])], "time": float(c.attrs["time"]),
               "steps": int(c.attrs["steps"]), "grains": int(c["grains/x"].shape[0])}
        if "sleep" in c:
            out["awake"] = int(np.count_nonzero(c["sleep/mobile"][:]))
        return out


@dataclass
class Results:
    """A sweep's results table (DIR/results.csv and .h5): one row per shape, speed and depth."""
    path: str
    columns: dict   # name -> numpy array (shape: array of str; complete: array of bool)
    cells: dict     # (shape, speed, depth) -> {"profiles": {...}, "fields": {...}}; one grid's cell per key
    row_cells: list = field(default_factory=list)  # row i's cell (/cells/c000i), {} without profiles

    def cell(self, row):
        """The seed-averaged profiles and fields of table row `row` (right for sweeps of several grids too)."""
        return self.row_cells[row] if row < len(self.row_cells) else {}

    def rows(self, **where):
        """Indices of the rows whose columns equal the given values, e.g. rows(shape="circle", depth=0.075)."""
        keep = np.ones(len(self.columns["shape"]), bool)
        for k, v in where.items():
            col = self.columns[k]
            keep &= (col == v) if col.dtype.kind in "US" else np.isclose(col, v)
        return np.flatnonzero(keep)


def load_results(path):
    """Reads DIR/results.csv or a table X.csv (and the seed-averaged profiles and fields of the .h5 beside it)."""
    directory = path if os.path.isdir(path) else os.path.dirname(path)
    csv_path = path if path.endswith(".csv") else os.path.join(directory, "results.csv")
    with open(csv_path, newline="") as fh:
        rows = list(csv.DictReader(r for r in fh if not r.startswith("#")))
    columns = {}
    for name in (rows[0].keys() if rows else []):
        vals = [r[name] for r in rows]
        if name == "shape":
            columns[name] = np.array(vals)
        elif name == "complete":
            columns[name] = np.array([v == "true" for v in vals])
        else:
            columns[name] = np.array([float(v) for v in vals])
    cells = {}
    h5_path = path if path.endswith(".h5") else os.path.splitext(csv_path)[0] + ".h5"  # X.csv beside X.h5
    if os.path.exists(h5_path):
        with h5py.File(h5_path, "r") as f:
            row_cells = []
            for name, c in sorted(f.get("cells", {}).items()):  # cNNNN: row NNNN of the table
                key = (_text(c.attrs["shape"]), float(c.attrs["speed"]), float(c.attrs["depth"]))
                row_cells.append({g: {k: c[g][k][:] for k in c[g]} for g in ("profiles", "fields") if g in c})
                cells[key] = row_cells[-1]
            return Results(csv_path, columns, cells, row_cells)
    return Results(csv_path, columns, cells)
