"""Opens a replica result with h5py (as a user would) and checks its layout; exit status 0 when it is whole."""
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    s = f["summary"].attrs
    for key in ("drag_mean", "drag_sem", "lift_mean", "lift_sem", "lift_top_mean", "lift_bottom_mean",
                "contacts_mean", "surface_height", "depth", "steps", "grains", "particle_steps", "wall_seconds"):
        assert key in s, key
        assert np.isfinite(s[key]), key
    rows = f["timeseries/time"].shape[0]
    for name, d in f["timeseries"].items():
        assert d.shape == (rows,), name
        assert "units" in d.attrs, name
    assert f["profiles/phi"].shape == f["profiles/lift"].shape == f["profiles/contacts"].shape
    n = f["fields/x"].shape[0]
    assert f["fields/vx"].shape == (n, n)
    def units(name, obj):
        if isinstance(obj, h5py.Dataset):
            assert "units" in obj.attrs, name
    f.visititems(units)
    assert "commit" in f["provenance"].attrs and "cpu_model" in f["provenance"].attrs
    assert f["config"][()].decode().startswith("seed")
print("ok")
