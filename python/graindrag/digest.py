"""Digests of replica results: what a results table needs, small enough to commit.

A digest is a result file (docs/results.md) keeping /config, /provenance, /summary, /settle, /profiles and
/timeseries_blocks (the series in at most 256 block means), and /fields and /timeseries only when asked: ~20 kB
instead of ~200 kB-1 MB. `graindrag sweep ... --results-from DIR` takes digests
(DIR/<replica id>.h5) into a sweep directory as finished results, and `graindrag aggregate` builds the table from
them (the fields of a cell average the runs that kept theirs). So a campaign run in slices over several sessions
commits digests as replicas finish, and a later session, on any machine, goes on from them.

    /usr/bin/python3 -m graindrag.digest RESULT.h5 OUT.h5 [--fields] [--timeseries]
"""
import os
import sys

import h5py

KEEP = ("config", "provenance", "summary", "settle", "profiles")
# Every digest also keeps the time series in at most BLOCKS consecutive block means (/timeseries_blocks): enough
# to ask how the error of a mean falls with the averaging length (docs/accuracy.md), at ~10 kB.
BLOCKS = 256
BLOCK_COLUMNS = ("time", "x", "drag", "lift", "lift_top", "lift_bottom", "contacts")


def _reattach_scales(src, dst, group):
    """HDF5's copy leaves the dimension scales' references (DIMENSION_LIST, REFERENCE_LIST) pointing into the source
    file: attach the copies again, as the source has them."""
    attached = [(name, d) for name, d in src[group].items()
                if isinstance(d, h5py.Dataset) and "DIMENSION_LIST" in d.attrs]
    for name, d in src[group].items():
        if isinstance(d, h5py.Dataset):
            for broken in ("DIMENSION_LIST", "REFERENCE_LIST"):
                if broken in dst[group][name].attrs:
                    del dst[group][name].attrs[broken]
    for name, d in attached:
        for dim, scales in enumerate(d.dims):
            for k in range(len(scales)):
                dst[group][name].dims[dim].attach_scale(dst[scales[k].name])


def make_digest(result, out, fields=False, timeseries=False):
    """Writes the digest of `result` to `out` atomically (a temporary beside it, renamed)."""
    tmp = os.path.join(os.path.dirname(os.path.abspath(out)), "." + os.path.basename(out) + ".tmp")
    extra = (("fields",) if fields else ()) + (("timeseries",) if timeseries else ())
    with h5py.File(result, "r") as src, h5py.File(tmp, "w") as dst:
        for name in KEEP + extra:
            src.copy(src[name], dst, name=name)
            if isinstance(src[name], h5py.Group):
                _reattach_scales(src, dst, name)
        for k, v in src.attrs.items():
            dst.attrs[k] = v
        write_blocks(src["timeseries"], dst)
    os.replace(tmp, out)


def write_blocks(ts, dst):
    """/timeseries_blocks: the means of `rows_per_block` consecutive rows (the last partial block dropped), one
    float32 dataset [block][column] (for error analysis, not for the means themselves: /summary has those)."""
    import numpy as np
    names = [c for c in BLOCK_COLUMNS if c in ts]
    rows = len(ts["time"])
    per = max(1, -(-rows // BLOCKS))
    n = rows // per
    blocks = np.stack([ts[c][: n * per].reshape(n, per).mean(axis=1) for c in names], axis=1)
    d = dst.create_dataset("timeseries_blocks", data=blocks.astype(np.float32))
    d.attrs["columns"] = names
    # Each column's unit, as its time series states it (`unit`, or `units` in files of the older layout).
    d.attrs["column_units"] = [ts[c].attrs.get("unit", ts[c].attrs.get("units", b"")) for c in names]
    d.attrs["rows_per_block"] = per


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a not in ("--fields", "--timeseries")]
    if len(args) != 2:
        sys.exit(__doc__)
    make_digest(args[0], args[1], "--fields" in sys.argv, "--timeseries" in sys.argv)
