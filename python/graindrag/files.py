"""Readers for graindrag's files: a replica result, a bed, a checkpoint's summary, a sweep's results table.

Every array comes back in SI units as numpy arrays; `units` maps each name to its unit as the file states it
(H5MD's notation: "m s-1", "N m", "1" for a pure number; older files wrote "m/s"). Counts come back as integers.
Fields are indexed [y][x] (row y upwards, column x along the drag), profiles by the bin of phi (0 at the
leading point, counter-clockwise, in [-pi, pi)). docs/results.md documents every group and attribute.
Files written before the units moved into `unit` attributes (results/paper/digests) are read the same way.
"""
import csv
import os
from dataclasses import dataclass, field

import h5py
import numpy as np


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _units(node):
    """The units of a group's scalar attributes: its compound attribute `unit` (one member per attribute), or in a
    file written before it, its list of "name: unit" strings `units`."""
    u = node.attrs.get("unit")
    if u is not None and getattr(u, "dtype", None) is not None and u.dtype.names:
        return {name: _text(u[name]) for name in u.dtype.names}
    out = {}
    for item in node.attrs.get("units", []):
        name, _, unit = _text(item).partition(": ")
        out[name] = unit
    return out


def _unit(dataset):
    """A dataset's unit: its attribute `unit` (or `units` in older files); "" when it has none."""
    u = dataset.attrs.get("unit", dataset.attrs.get("units"))
    return "" if u is None else _text(u)


def _value(v):
    """An attribute as Python: str for text, int for integers, float for reals."""
    if isinstance(v, bytes):
        return v.decode()
    return v.item() if hasattr(v, "item") else v


def _scalars(node):
    """A group's scalar attributes, without their units."""
    return {k: _value(v) for k, v in node.attrs.items() if k not in ("unit", "units")}


def _arrays(group, prefix, units):
    """Every dataset of `group` as an array, its unit in units[prefix + name]."""
    out = {}
    for k, d in group.items():
        if isinstance(d, h5py.Dataset):
            out[k] = d[()]
            units[prefix + k] = _unit(d)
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
    """One frame of /particles/all: every grain, in the order of its id, and the intruder's centre. Units (also in
    Replica.units under "particles/<name>"): time s, x and y m (the container's corner at 0, y upwards), vx and vy
    m s-1, radius m, omega rad s-1 (counter-clockwise positive), mass kg; step, id and species have none.
    id, species and mass are the same in every frame (H5MD's time-independent elements); species is each grain's
    name in the file's enumeration ("small", "large"). Results written before frames held them have None there."""
    time: float
    step: int
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    radius: np.ndarray
    omega: np.ndarray | None = None
    intruder_x: float | None = None   # m
    intruder_y: float | None = None   # m
    id: np.ndarray | None = None
    species: np.ndarray | None = None
    mass: np.ndarray | None = None


def _species(dataset):
    """An HDF5 enumeration per grain as the names it stands for."""
    code = h5py.check_enum_dtype(dataset.dtype)   # {"small": 0, "large": 1}
    values = dataset[()]
    names = np.empty(values.shape, dtype=f"U{max(map(len, code))}")
    for name, c in code.items():
        names[values == c] = name
    return names


def _snapshots(f, units):
    """The frames of /particles (none in a result without snapshots), their units into `units`."""
    if "particles/all/position" not in f:
        return []
    p = f["particles/all"]
    frames = {name: p[name]["value"][:] if name in p else None for name in ("position", "velocity", "radius", "omega")}
    grains = {name: p[name][()] if name in p else None for name in ("id", "mass")}
    grains["species"] = _species(p["species"]) if "species" in p else None
    for name in (*frames, *grains):
        if name in p:  # a time-dependent element's unit is on its value
            units[f"particles/{name}"] = _unit(p[name]["value"] if name in frames else p[name])
    intruder = f["particles/intruder/position/value"][:] if "particles/intruder/position" in f else None
    if intruder is not None:
        units["particles/intruder/position"] = _unit(f["particles/intruder/position/value"])
    pos, vel, omega = frames["position"], frames["velocity"], frames["omega"]
    times, steps = p["position/time"][:], p["position/step"][:]
    return [Snapshot(float(times[k]), int(steps[k]), pos[k, :, 0], pos[k, :, 1], vel[k, :, 0], vel[k, :, 1],
                     frames["radius"][k], None if omega is None else omega[k],
                     None if intruder is None else float(intruder[k, 0, 0]),
                     None if intruder is None else float(intruder[k, 0, 1]), **grains)
            for k in range(len(times))]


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
        return self.config["intruder.shape"]

    @property
    def intruder_radius(self):
        return 0.5 * self.config["intruder.diameter"]

    def intruder_at(self, time):
        """The intruder centre (x, y) in m at drag time `time`: it starts at intruder.start_x and moves at V."""
        return (self.config["intruder.start_x"] + self.summary["speed"] * time,
                self.summary["intruder_height"])

    def window(self):
        """The averaging window as intruder displacements (m)."""
        return self.summary["window_start"], self.summary["window_end"]


def load_replica(path):
    """Reads a replica result (graindrag run --out PATH). `units` has the summary's names as they are ("drag_mean")
    and the others under their group ("settle/time", "timeseries/drag", "profiles/lift", "fields/vx"), the
    snapshots' under "particles/" ("particles/position", "particles/mass"; Snapshot)."""
    with h5py.File(path, "r") as f:
        summary = _scalars(f["summary"])
        settle = _scalars(f["settle"])
        units = dict(_units(f["summary"]))
        units.update({f"settle/{k}": u for k, u in _units(f["settle"]).items()})
        ts = _arrays(f["timeseries"], "timeseries/", units) if "timeseries" in f else {}
        profiles = _arrays(f["profiles"], "profiles/", units) if "profiles" in f else {}
        fields = _arrays(f["fields"], "fields/", units) if "fields" in f else {}
        if "fields" in f:
            fields["frames"] = int(f["fields"].attrs.get("frames", 0))
        snaps = _snapshots(f, units)
        prov = {k: _text(v) if isinstance(v, bytes) else v for k, v in f["provenance"].attrs.items()}
        return Replica(path, summary, settle, ts, profiles, fields, snaps, _config(f), prov, units)


@dataclass
class Bed:
    """A settled bed (graindrag settle): the grains, the held intruder (None in a shared bed, bed.shared, which
    settles without one), the settling report."""
    path: str
    grains: dict
    intruder: dict
    settle: dict
    config: dict
    units: dict = field(default_factory=dict)   # "grains/x", "intruder/x", "settle/time", ...


def load_bed(path):
    """Reads a settled bed (graindrag settle --out PATH). `grains` maps each array of /bed/grains to one value per
    grain in memory order (x, y, vx, vy, omega, fx, fy, torque, radius, mass, inertia, and `id`, which grain it is);
    `intruder` the held intruder's x, y, radius, vx, vy and shape; `settle` the settling report. `units` has them
    under their group: "grains/x" is "m", "intruder/vx" "m s-1", "settle/ke_per_grain" "J"."""
    with h5py.File(path, "r") as f:
        units = {}
        g = _arrays(f["bed/grains"], "grains/", units)
        intruder = None
        if "bed/intruder" in f:
            intruder = _scalars(f["bed/intruder"])
            units.update({f"intruder/{k}": u for k, u in _units(f["bed/intruder"]).items()})
        settle = _scalars(f["settle"])
        units.update({f"settle/{k}": u for k, u in _units(f["settle"]).items()})
        return Bed(path, g, intruder, settle, _config(f), units)


@dataclass
class CheckpointSummary:
    """Where a run's checkpoint (graindrag run --checkpoint PATH) stands."""
    path: str
    phase: str            # "settle" or "drag"
    time: float           # s into the phase
    steps: int            # steps of the phase
    wall_seconds: float   # s spent on the phase
    grains: int
    awake: int | None     # grains awake in a drag with sleeping grains (sleep.enabled), else None
    units: dict = field(default_factory=dict)   # each of the above but path and phase -> its unit


def checkpoint_summary(path):
    """Reads where a checkpoint stands (docs/results.md lists all it holds)."""
    with h5py.File(path, "r") as f:
        c = f["checkpoint"]
        units = {k: u for k, u in _units(c).items() if k != "phase"} | {"grains": "1", "awake": "1"}  # phase: text
        awake = int(np.count_nonzero(c["sleep/mobile"][:])) if "sleep" in c else None
        return CheckpointSummary(path, ["settle", "drag"][int(c.attrs["phase"])], float(c.attrs["time"]),
                                 int(c.attrs["steps"]), float(c.attrs["wall_seconds"]), int(c["grains/x"].shape[0]),
                                 awake, units)


@dataclass
class Results:
    """A sweep's results table (DIR/results.csv and .h5): one row per shape, speed and depth."""
    path: str
    columns: dict   # name -> numpy array (shape: array of str; complete: array of bool; counts: int)
    cells: dict     # (shape, speed, depth) -> {"profiles": {...}, "fields": {...}}; one grid's cell per key
    row_cells: list = field(default_factory=list)  # row i's cell (/cells/c000i), {} without profiles
    units: dict = field(default_factory=dict)  # column -> unit ("" for text; empty for tables written before)

    def cell(self, row):
        """The seed-averaged profiles and fields of table row `row` (right for sweeps of several grids too)."""
        return self.row_cells[row] if row < len(self.row_cells) else {}

    def rows(self, **where):
        """Indices of the rows whose columns equal the given values, e.g. rows(shape="circle", depth=0.075)."""
        keep = np.ones(len(self.columns["shape"]), bool)
        for k, v in where.items():
            keep &= matches(self.columns[k], v)
        return np.flatnonzero(keep)


def matches(column, value):
    """Where a table column equals value: numbers to rounding, booleans and text exactly."""
    return np.isclose(column, value) if column.dtype.kind in "fiu" else column == value


UNITS_LINE = "# units: "
COUNTS = ("runs", "planned", "failed")


def _column(name, values):
    """A table column as numbers, booleans or text: the counts are integers, a column of "true" and "false" (complete,
    or a swept boolean key) booleans, one that reads as numbers floats, any other (shape, a swept text or array key
    such as drag.precision or snapshots.times) text as written."""
    if name in COUNTS:
        return np.array([int(v) for v in values])
    if values and all(v in ("true", "false") for v in values):
        return np.array([v == "true" for v in values])
    try:
        return np.array([float(v) for v in values])
    except ValueError:
        return np.array(values)


def load_results(path):
    """Reads DIR/results.csv or a table X.csv (and the seed-averaged profiles and fields of the .h5 beside it). The
    comment line "# units: ..." above the header gives each column's unit; other comment lines are skipped."""
    if os.path.isdir(path):
        csv_path = os.path.join(path, "results.csv")
    else:
        csv_path = os.path.splitext(path)[0] + ".csv"  # X.csv, or the X.csv beside X.h5
    with open(csv_path, newline="") as fh:
        lines = fh.read().splitlines()
    unit_fields = next((next(csv.reader([line[len(UNITS_LINE):]])) for line in lines if line.startswith(UNITS_LINE)),
                       None)
    rows = list(csv.reader(line for line in lines if not line.startswith("#")))
    header, body = (rows[0], rows[1:]) if rows else ([], [])
    columns = {name: _column(name, [r[c] for r in body]) for c, name in enumerate(header)}
    units = dict(zip(header, unit_fields)) if unit_fields and len(unit_fields) == len(header) else {}
    cells = {}
    h5_path = path if path.endswith(".h5") else os.path.splitext(csv_path)[0] + ".h5"  # X.csv beside X.h5
    if os.path.exists(h5_path):
        with h5py.File(h5_path, "r") as f:
            row_cells = []
            # cN: row N of the table (N has 4 digits or more: sorted as a number).
            for name, c in sorted(f.get("cells", {}).items(), key=lambda item: int(item[0][1:])):
                key = (_text(c.attrs["shape"]), float(c.attrs["speed"]), float(c.attrs["depth"]))
                row_cells.append({g: {k: c[g][k][:] for k in c[g]} for g in ("profiles", "fields") if g in c})
                cells[key] = row_cells[-1]
            return Results(csv_path, columns, cells, row_cells, units)
    return Results(csv_path, columns, cells, units=units)
