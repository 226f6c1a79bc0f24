"""Opens a replica result with h5py (as a user would) and checks its layout; exit status 0 when it is whole.
Every numeric dataset has its `unit` (H5MD's notation), but what is no quantity (H5MD's step, id, species);
/summary and /settle name a unit for each numeric attribute; the file is H5MD (tests/h5md_conformance.py)."""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import h5md_conformance  # noqa: E402

NO_UNIT = ("step", "id", "species")

with h5py.File(sys.argv[1], "r") as f:
    s = f["summary"].attrs
    for key in ("drag_mean", "drag_sem", "lift_mean", "lift_sem", "lift_top_mean", "lift_bottom_mean",
                "contacts_mean", "surface_height", "depth", "steps", "grains", "particle_steps", "wall_seconds"):
        assert key in s, key
        assert np.isfinite(s[key]), key
    for key in ("steps", "grains", "particle_steps", "window_samples", "seed"):
        assert s[key].dtype.kind == "u", key  # counts are integers
    for group in ("summary", "settle", "profiles", "fields"):
        unit = f[group].attrs["unit"]
        numeric = {k for k, v in f[group].attrs.items() if k != "unit" and np.asarray(v).dtype.kind in "fiu"}
        assert numeric == set(unit.dtype.names), (group, numeric ^ set(unit.dtype.names))
    rows = f["timeseries/time"].shape[0]
    for name, d in f["timeseries"].items():
        assert d.shape == (rows,), name
        assert "unit" in d.attrs, name
    assert f["profiles/phi"].shape == f["profiles/lift"].shape == f["profiles/contacts"].shape
    n = f["fields/x"].shape[0]
    assert f["fields/vx"].shape == (n, n)
    assert f["fields/count"].dtype.kind == "u"

    def units(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu" and name.split("/")[-1] not in NO_UNIT:
            assert "unit" in obj.attrs and "units" not in obj.attrs, name
    f.visititems(units)
    assert "commit" in f["provenance"].attrs and "cpu_model" in f["provenance"].attrs
    assert f["config"][()].decode().startswith("seed")
problems = h5md_conformance.violations(sys.argv[1])
assert not problems, problems
print("ok")
