"""graindrag's results from Python: readers for replica results, beds, checkpoints and sweep tables
(graindrag.files), and the pictures of `graindrag plot` (graindrag.plot). Over h5py, numpy and matplotlib.

    import graindrag
    r = graindrag.load_replica("r.h5")
    r.summary["drag_mean"], r.timeseries["drag"], r.fields["packing_fraction"]   # fields are [y][x]
    t = graindrag.load_results("runs/demo")
    t.columns["drag_mean"][t.rows(shape="circle", depth=0.045)]
"""
from .files import (Bed, CheckpointSummary, Replica, Results, Snapshot, checkpoint_summary, load_bed, load_replica,
                    load_results)

__all__ = ["Bed", "CheckpointSummary", "Replica", "Results", "Snapshot", "checkpoint_summary", "load_bed",
           "load_replica", "load_results"]
