"""Digests of replica results: what a results table needs, small enough to commit.

A digest is a result file (docs/results.md) keeping /config, /provenance, /summary, /settle and /profiles, and
/fields and /timeseries only when asked: ~10 kB instead of ~200 kB. `graindrag sweep ... --results-from DIR` takes digests
(DIR/<replica id>.h5) into a sweep directory as finished results, and `graindrag aggregate` builds the table from
them (the fields of a cell average the runs that kept theirs). So a campaign run in slices over several sessions
commits digests as replicas finish, and a later session, on any machine, goes on from them.

    /usr/bin/python3 -m graindrag.digest RESULT.h5 OUT.h5 [--fields] [--timeseries]
"""
import os
import sys

import h5py

KEEP = ("config", "provenance", "summary", "settle", "profiles")


def make_digest(result, out, fields=False, timeseries=False):
    """Writes the digest of `result` to `out` atomically (a temporary beside it, renamed)."""
    tmp = os.path.join(os.path.dirname(os.path.abspath(out)), "." + os.path.basename(out) + ".tmp")
    extra = (("fields",) if fields else ()) + (("timeseries",) if timeseries else ())
    with h5py.File(result, "r") as src, h5py.File(tmp, "w") as dst:
        for name in KEEP + extra:
            src.copy(src[name], dst, name=name)
        for k, v in src.attrs.items():
            dst.attrs[k] = v
    os.replace(tmp, out)


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a not in ("--fields", "--timeseries")]
    if len(args) != 2:
        sys.exit(__doc__)
    make_digest(args[0], args[1], "--fields" in sys.argv, "--timeseries" in sys.argv)
