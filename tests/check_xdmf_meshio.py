"""Opens a result's XDMF files with meshio (Debian's python3-meshio), as a meshio user would, and checks what it
reads against the HDF5 file's H5MD snapshots: the frames and their times, every grain's position, velocity,
radius, angular velocity, id and species in every frame, and the intruder's outline: a closed counter-clockwise loop of
points at distance R from the intruder's centre of that frame. Exit status 0 and "ok" when all hold.
    /usr/bin/python3 tests/check_xdmf_meshio.py RESULT.h5 SCENE.xdmf INTRUDER.xdmf R
"""
import math
import sys

import h5py
import meshio
import numpy as np

h5_path, scene, intruder_file, R = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])

with h5py.File(h5_path, "r") as f:
    times = f["particles/all/position/time"][()]
    position = f["particles/all/position/value"][()]
    velocity = f["particles/all/velocity/value"][()]
    radius = f["particles/all/radius/value"][()]
    omega = f["particles/all/omega/value"][()]
    ids = f["particles/all/id"][()]
    species = f["particles/all/species"][()]
    centre = f["particles/intruder/position/value"][()][:, 0, :]
F, N = position.shape[:2]
assert F >= 2, "the check needs frames that differ"

# The scene file: meshio's reader takes its last temporal collection, the grains, with the mesh of the first frame.
with meshio.xdmf.TimeSeriesReader(scene) as r:
    assert r.num_steps == F, (r.num_steps, F)
    points, cells = r.read_points_cells()
    assert np.array_equal(points, position[0]), "the mesh is frame 0's positions"
    assert [c.type for c in cells] == ["vertex"] and np.array_equal(np.ravel(cells[0].data), np.arange(N)), cells
    for k in range(F):
        t, point_data, cell_data = r.read_data(k)
        assert t == times[k], (k, t, times[k])
        assert sorted(point_data) == ["id", "omega", "radius", "species", "vx", "vy", "x", "y"], sorted(point_data)
        assert not cell_data, cell_data
        for name, want in (("x", position[k, :, 0]), ("y", position[k, :, 1]), ("vx", velocity[k, :, 0]),
                           ("vy", velocity[k, :, 1]), ("radius", radius[k]), ("omega", omega[k]), ("id", ids),
                           ("species", species)):
            got = point_data[name]
            assert got.shape == (N,) and np.array_equal(got, want), (k, name)
assert not np.array_equal(position[0], position[-1]), "the grains moved: the frames are told apart"

with meshio.xdmf.TimeSeriesReader(intruder_file) as r:
    assert r.num_steps == F, (r.num_steps, F)
    points, cells = r.read_points_cells()
    assert [c.type for c in cells] == ["line"], cells
    segments = cells[0].data
    n = len(points)
    assert n >= 3 and np.array_equal(segments, np.column_stack([np.arange(n), (np.arange(n) + 1) % n])), segments
    for k in range(F):
        t, point_data, _ = r.read_data(k)
        assert t == times[k], (k, t, times[k])
        xy = np.column_stack([point_data["x"], point_data["y"]])
        if k == 0:
            assert np.array_equal(xy, points[:, :2]), "the mesh is frame 0's outline"
        d = xy - centre[k]
        assert np.allclose(np.hypot(d[:, 0], d[:, 1]), R, rtol=1e-12, atol=0), (k, "not at distance R")
        angle = np.arctan2(d[:, 1], d[:, 0])
        turn = np.append(np.diff(angle), angle[0] - angle[-1]) % (2 * math.pi)  # the last segment closes the loop
        assert np.all(turn > 0) and math.isclose(turn.sum(), 2 * math.pi, rel_tol=1e-9), (k, "not one loop round")
print("ok")
