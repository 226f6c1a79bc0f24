// Snapshots: an independent reader (h5py, with the standard library's XML parser) checks the H5MD layout
// and that every XDMF reference names a dataset of the stated dims that holds the frame's data; meshio and,
// where installed, ParaView read the XDMF files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "io/h5md.hpp"
#include "io/snapshots.hpp"
#include "io/xdmf.hpp"
#include "tests/test_io_support.hpp"

namespace gd::test {
namespace {

namespace fs = std::filesystem;

// Values exactly representable in binary, so that Python's arithmetic reproduces them bit for bit.
std::vector<io::Snapshot> frames(std::size_t count, std::size_t grains) {
  std::vector<io::Snapshot> out;
  for (std::size_t f = 0; f < count; ++f) {
    io::Snapshot s{0.25 * static_cast<double>(f) + 0.5,
                   1000 * static_cast<std::int64_t>(f),
                   {}, {}, {}, {}, {}, {},
                   0.0625 * static_cast<double>(f) + 0.25,
                   0.125 - 0.5 * static_cast<double>(f)};
    for (std::size_t i = 0; i < grains; ++i) {
      const double fi = static_cast<double>(f), ii = static_cast<double>(i);
      s.x.push_back(0.5 * ii + 0.125 * fi);
      s.y.push_back(-0.25 * ii + fi);
      s.vx.push_back(0.0625 * ii - fi);
      s.vy.push_back(2.0 * ii + 0.5 * fi);
      s.radius.push_back(0.125 + 0.0625 * ii);
      s.omega.push_back(3.0 * ii - 0.5 * fi);
    }
    out.push_back(std::move(s));
  }
  return out;
}

constexpr const char* checker = R"PY(
import os, sys
import numpy as np
import h5py
import xml.etree.ElementTree as ET

h5_path, xdmf_path, intruder_path = sys.argv[1], sys.argv[2], sys.argv[3]
F, N = int(sys.argv[4]), int(sys.argv[5])
W, H = float(sys.argv[6]), float(sys.argv[7])

f = np.arange(F, dtype=float)[:, None]
i = np.arange(N, dtype=float)[None, :]
expected = {'x': 0.5 * i + 0.125 * f, 'y': -0.25 * i + f, 'vx': 0.0625 * i - f, 'vy': 2.0 * i + 0.5 * f,
            'radius': 0.125 + 0.0625 * i + 0.0 * f, 'omega': 3.0 * i - 0.5 * f}
times = 0.25 * np.arange(F) + 0.5
steps = 1000 * np.arange(F)

def check(ok, what):
    if not ok:
        print('FAIL:', what)
        sys.exit(1)

def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)

def dims(item):
    return [int(d) for d in item.get('Dimensions').split()]

h5 = h5py.File(h5_path, 'r')
check(list(h5['h5md'].attrs['version']) == [1, 1], 'h5md version')
check(text(h5['h5md/author'].attrs['name']) == 'Ada Lovelace', 'h5md author: the person given')
check(text(h5['h5md/creator'].attrs['name']) == 'graindrag', 'h5md creator name')
check(text(h5['h5md/creator'].attrs['version']) != '', 'h5md creator version')
box = h5['particles/all/box']
check(int(box.attrs['dimension']) == 2, 'box dimension')
check([text(b) for b in box.attrs['boundary']] == ['none', 'none'], 'box boundary')
check(list(box['edges'][()]) == [W, H] and text(box['edges'].attrs['unit']) == 'm', 'box edges')
for name, shape, unit in [('all/position', (F, N, 2), 'm'), ('all/velocity', (F, N, 2), 'm s-1'),
                          ('all/radius', (F, N), 'm'), ('all/omega', (F, N), 'rad s-1'), ('intruder/position', (F, 1, 2), 'm')]:
    g = h5['particles/' + name]
    check(g['value'].shape == shape and g['value'].dtype == np.float64, name + '/value shape and type')
    check(text(g['value'].attrs['unit']) == unit, name + '/value unit')
    check(g['step'].dtype.kind == 'i' and np.array_equal(g['step'][()], steps), name + '/step')
    check('unit' not in g['step'].attrs, name + '/step has no unit')
    check(np.array_equal(g['time'][()], times) and text(g['time'].attrs['unit']) == 's', name + '/time')
all_ = h5['particles/all']
check(np.array_equal(all_['id'][()], np.arange(N)) and all_['id'].dtype.kind == 'i', 'id')
species = h5py.check_enum_dtype(all_['species'].dtype)
check(species == {'small': 0, 'large': 1}, 'species names')
check(np.array_equal(all_['species'][()], np.arange(N) % 2), 'species')
check(np.array_equal(all_['mass'][()], 1.0 + np.arange(N) % 2) and text(all_['mass'].attrs['unit']) == 'kg', 'mass')
pos, vel = h5['particles/all/position/value'][()], h5['particles/all/velocity/value'][()]
check(np.array_equal(pos[..., 0], expected['x']) and np.array_equal(pos[..., 1], expected['y']), 'positions')
check(np.array_equal(vel[..., 0], expected['vx']) and np.array_equal(vel[..., 1], expected['vy']), 'velocities')
check(np.array_equal(h5['particles/all/radius/value'][()], expected['radius']), 'radii')
check(np.array_equal(h5['particles/all/omega/value'][()], expected['omega']), 'angular velocities')
intruder = h5['particles/intruder/position/value'][()][:, 0, :]
check(np.array_equal(intruder[:, 0], 0.0625 * np.arange(F) + 0.25), 'intruder x')
check(np.array_equal(intruder[:, 1], 0.125 - 0.5 * np.arange(F)), 'intruder y')
check(list(h5['particles/intruder/box/edges'][()]) == [W, H], 'intruder box edges')

heavy_items_read = 0

def hdf_dataset(item, kind='f'):
    global heavy_items_read
    check(item.get('Format') == 'HDF', 'heavy data in HDF')
    check(item.get('NumberType') == ('Float' if kind == 'f' else 'Int') and item.get('Precision') == '8', '64 bits')
    file, path = item.text.strip().split(':', 1)
    check(file == os.path.basename(h5_path), 'file name ' + file)
    check(path in h5, path + ' exists')
    ds = h5[path]
    check(list(ds.shape) == dims(item), path + ' has the stated dims')
    check(ds.dtype.kind == kind and ds.dtype.itemsize == 8, path + ' holds the stated type')
    heavy_items_read += 1
    return ds

def view(item):
    ds = hdf_dataset(item)
    check(ds.is_virtual and all(s.file_name == '.' for s in ds.virtual_sources()), ds.name + ': a view, no copy')
    check('unit' in ds.attrs, ds.name + ' has a unit')
    return ds[()]

def inline(item, kind):
    check(item.get('Format') == 'XML', 'inline')
    return np.array(item.text.split(), dtype=kind).reshape(dims(item))

root = ET.parse(xdmf_path).getroot()
check(root.tag == 'Xdmf' and root.get('Version') == '3.0', 'Xdmf 3.0 root')
collections = root.findall('Domain/Grid')
check([c.get('Name') for c in collections] == ['intruder', 'grains'], 'the intruder, then the grains (meshio: last)')
for c in collections:
    check(c.get('GridType') == 'Collection' and c.get('CollectionType') == 'Temporal', c.get('Name') + ' temporal')
grids = collections[1].findall('Grid')
check(len(grids) == F, 'one grid per frame')
for k, grid in enumerate(grids):
    check(float(grid.find('Time').get('Value')) == times[k], 'time of frame %d' % k)
    topology = grid.find('Topology')
    check(topology.get('TopologyType') == 'Polyvertex' and int(topology.get('NumberOfElements')) == N, 'points')
    check(np.array_equal(hdf_dataset(topology.find('DataItem'), 'i')[()], np.arange(N)), 'point k is grain k')
    geometry = grid.find('Geometry')
    check(geometry.get('GeometryType') == 'XY', 'XY geometry')
    xy = view(geometry.find('DataItem'))
    check(np.array_equal(xy[:, 0], expected['x'][k]) and np.array_equal(xy[:, 1], expected['y'][k]), 'xy %d' % k)
    attributes = {a.get('Name'): a for a in grid.findall('Attribute')}
    check(sorted(attributes) == ['id', 'omega', 'radius', 'species', 'vx', 'vy', 'x', 'y'], 'attributes')
    for name, a in attributes.items():
        check(a.get('Center') == 'Node' and a.get('AttributeType') == 'Scalar', name + ' on the points')
        if name in ('id', 'species'):  # the same every frame: the datasets themselves, as numbers
            want = all_['id'][()] if name == 'id' else all_['species'][()].astype(np.int64)
            check(np.array_equal(hdf_dataset(a.find('DataItem'), 'i')[()], want), '%s of frame %d' % (name, k))
        else:
            check(np.array_equal(view(a.find('DataItem')), expected[name][k]), '%s of frame %d' % (name, k))
check(heavy_items_read == sum(1 for d in root.iter('DataItem') if d.get('Format') == 'HDF'), 'all refs read')
check(heavy_items_read == 10 * F, 'ten references per frame')
check(sorted(h5['xdmf']) == sorted(['frame%d' % k for k in range(F)] + ['species']),
      'a group of views per frame and the species as numbers, no more')
outline = np.array([[0.5, 0.0], [0.0, 0.5], [-0.5, 0.0], [0.0, -0.5]])
frames = collections[0].findall('Grid')
check(len(frames) == F, 'one outline per frame')
for k, grid in enumerate(frames):
    check(float(grid.find('Time').get('Value')) == times[k], 'intruder time of frame %d' % k)
    topology = grid.find('Topology')
    check(topology.get('TopologyType') == 'Polyline' and topology.get('NodesPerElement') == '2', 'segments')
    check(topology.get('NumberOfElements') == '4', 'four of them')
    check(inline(topology.find('DataItem'), int).tolist() == [[0, 1], [1, 2], [2, 3], [3, 0]], 'a closed loop')
    xy = inline(grid.find('Geometry/DataItem'), float)
    centre = np.array([0.0625 * k + 0.25, 0.125 - 0.5 * k])
    check(np.array_equal(xy, centre + outline), 'outline of frame %d' % k)
    attributes = {a.get('Name'): inline(a.find('DataItem'), float) for a in grid.findall('Attribute')}
    check(sorted(attributes) == ['x', 'y'], 'x and y on the outline')
    check(np.array_equal(attributes['x'], xy[:, 0]) and np.array_equal(attributes['y'], xy[:, 1]), 'its x and y')
alone = ET.parse(intruder_path).getroot()
check(alone.get('Version') == '3.0' and len(alone.findall('Domain/Grid')) == 1, 'the intruder alone: one collection')
mine = alone.find('Domain/Grid')
mine.tail = collections[0].tail = None  # the whitespace after it
check(ET.tostring(mine) == ET.tostring(collections[0]), "the scene's intruder collection")
print('OK')
)PY";

// Grain k: species k % 2 (small, large), mass 1 or 2 kg.
io::Grains grains(std::size_t n) {
  io::Grains g;
  g.species_names = {"small", "large"};
  for (std::size_t k = 0; k < n; ++k) {
    g.id.push_back(static_cast<std::int64_t>(k));
    g.species.push_back(static_cast<std::int8_t>(k % 2));
    g.mass.push_back(1.0 + static_cast<double>(k % 2));
  }
  return g;
}

// Runs a shell command; returns its exit status and puts its output, stderr included, in `output`.
int run(const std::string& command, std::string& output) {
  output.clear();
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), p)) output += buf.data();
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

constexpr std::size_t kFrames = 4, kGrains = 5;
constexpr double kWidth = 0.3, kHeight = 0.2;
// The intruder's outline about its centre: the checker below states it again.
const std::vector<std::array<double, 2>> kOutline{{0.5, 0.0}, {0.0, 0.5}, {-0.5, 0.0}, {0.0, -0.5}};

// replica.h5 with replica.xdmf and replica.intruder.xdmf beside it, written as a replica would write them.
fs::path write_replica(const fs::path& dir) {
  const std::vector<io::Snapshot> s = frames(kFrames, kGrains);
  io::write_atomically(dir / "replica.h5", [&](const fs::path& tmp) {
    io::h5::File f = io::h5::File::create(tmp);
    setenv("GRAINDRAG_AUTHOR", "Ada Lovelace", 1);
    io::write_h5md_metadata(f.root());
    io::write_h5md_snapshots(f.root(), s, grains(kGrains), kWidth, kHeight);
    io::write_xdmf_views(f.root(), kFrames, grains(kGrains));
    f.close();
  });
  io::write_text_atomically(dir / "replica.xdmf", io::xdmf_for_h5md("replica.h5", kGrains, s, kOutline));
  io::write_text_atomically(dir / "replica.intruder.xdmf", io::xdmf_for_intruder(s, kOutline));
  return dir / "replica.xdmf";
}

TEST(IoSnapshots, H5mdAndXdmfReadByH5pyMatchTheFrames) {
  std::string out;
  ASSERT_EQ(run("/usr/bin/python3 -c 'import h5py, numpy'", out), 0)
      << "Debian's python3 with h5py is needed to check snapshot files (scripts/setup.sh installs python3-h5py):\n"
      << out;
  const fs::path dir = scratch_dir(), xdmf = write_replica(dir), script = dir / "check_h5md.py";
  std::ofstream(script) << checker;
  std::ostringstream command;  // paths print quoted
  command.precision(17);
  command << "/usr/bin/python3 " << script << ' ' << dir / "replica.h5" << ' ' << xdmf << ' '
          << dir / "replica.intruder.xdmf" << ' ' << kFrames << ' ' << kGrains << ' ' << kWidth << ' ' << kHeight;
  EXPECT_EQ(run(command.str(), out), 0) << out;
  EXPECT_EQ(out, "OK\n");
}

// meshio reads the frames' values and the outline (kOutline: four points at distance 0.5 from the centre).
TEST(IoSnapshots, MeshioReadsTheFramesAndTheOutline) {
  const fs::path dir = scratch_dir(), xdmf = write_replica(dir);
  std::ostringstream command;
  command << "/usr/bin/python3 " << fs::path(GRAINDRAG_SOURCE_DIR) / "tests/check_xdmf_meshio.py" << ' '
          << dir / "replica.h5" << ' ' << xdmf << ' ' << dir / "replica.intruder.xdmf" << " 0.5";
  std::string out;
  EXPECT_EQ(run(command.str(), out), 0) << out;
  EXPECT_EQ(out, "ok\n");
}

// ParaView's readers, where ParaView is installed (the project does not require it): the legacy "XDMF Reader"
// and both Xdmf3 readers see the intruder's outline, then the grains, with their values, in every frame.
constexpr const char* paraview_checker = R"PY(
import sys
from paraview import servermanager, simple
xdmf, F, N = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
outline = [(0.5, 0.0), (0.0, 0.5), (-0.5, 0.0), (0.0, -0.5)]
for reader in (simple.XDMFReader(FileNames=[xdmf]), simple.Xdmf3ReaderT(FileName=[xdmf]),
               simple.Xdmf3ReaderS(FileName=[xdmf])):
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    assert times == [0.25 * k + 0.5 for k in range(F)], times
    for k, t in enumerate(times):
        reader.UpdatePipeline(t)
        leaves, it = [], servermanager.Fetch(reader).NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            leaves.append(it.GetCurrentDataObject())
            it.GoToNextItem()
        assert len(leaves) == 2, (reader, len(leaves))
        intruder, grid = leaves
        assert intruder.GetNumberOfPoints() == 4 and intruder.GetNumberOfCells() == 4, reader
        for j, (dx, dy) in enumerate(outline):
            assert intruder.GetPoint(j) == (0.0625 * k + 0.25 + dx, 0.125 - 0.5 * k + dy, 0.0), (reader, k, j)
        assert grid.GetNumberOfPoints() == N, grid.GetNumberOfPoints()
        data = grid.GetPointData()
        for i in range(N):
            assert grid.GetPoint(i) == (0.5 * i + 0.125 * k, -0.25 * i + k, 0.0), (k, i, grid.GetPoint(i))
            assert data.GetArray('radius').GetValue(i) == 0.125 + 0.0625 * i, (k, i)
            assert data.GetArray('vx').GetValue(i) == 0.0625 * i - k, (k, i)
            assert data.GetArray('vy').GetValue(i) == 2.0 * i + 0.5 * k, (k, i)
            assert data.GetArray('omega').GetValue(i) == 3.0 * i - 0.5 * k, (k, i)
    simple.Delete(reader)
print('OK')
)PY";

TEST(IoSnapshots, ParaViewsXdmfReadersShowTheFrames) {
  // GRAINDRAG_PVBATCH: a ParaView installed elsewhere than Debian's.
  const char* env = std::getenv("GRAINDRAG_PVBATCH");
  const std::string pvbatch = env && *env ? env : "/usr/bin/pvbatch";
  if (access(pvbatch.c_str(), X_OK) != 0) GTEST_SKIP() << "ParaView's pvbatch is not installed";
  const fs::path dir = scratch_dir(), xdmf = write_replica(dir), script = dir / "check_paraview.py";
  std::ofstream(script) << paraview_checker;
  std::ostringstream command;
  command << pvbatch << " --force-offscreen-rendering " << script << ' ' << fs::absolute(xdmf) << ' ' << kFrames
          << ' ' << kGrains;
  std::string out;
  EXPECT_EQ(run(command.str(), out), 0) << out;
  EXPECT_TRUE(out.ends_with("OK\n")) << out;
}

TEST(IoSnapshots, NoFramesWriteNothing) {
  io::h5::File f = io::h5::File::create(scratch_dir() / "empty.h5");
  io::write_h5md_snapshots(f.root(), {}, grains(0), 1.0, 1.0);
  EXPECT_TRUE(f.root().children().empty());
  EXPECT_EQ(io::xdmf_for_h5md("empty.h5", 0, {}, kOutline), "");
  EXPECT_EQ(io::xdmf_for_intruder({}, kOutline), "");
  EXPECT_EQ(io::xdmf_for_intruder(frames(2, 3), {}), "");
}

TEST(IoSnapshots, RaggedFramesAreRejectedBeforeAnythingIsWritten) {
  io::h5::File f = io::h5::File::create(scratch_dir() / "ragged.h5");
  std::vector<io::Snapshot> s = frames(3, 4);
  s[2].vy.pop_back();
  EXPECT_THROW(io::write_h5md_snapshots(f.root(), s, grains(4), 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(io::write_h5md_snapshots(f.root(), frames(3, 4), grains(3), 1.0, 1.0), std::invalid_argument);
  EXPECT_TRUE(f.root().children().empty());
  EXPECT_THROW(io::xdmf_for_h5md("ragged.h5", 4, s, {}), std::invalid_argument);
  EXPECT_THROW(io::xdmf_for_h5md("ragged.h5", 5, frames(3, 4), {}), std::invalid_argument);
}

TEST(IoSnapshots, XdmfEscapesTheFileName) {
  const std::string x = io::xdmf_for_h5md("a&b<c>.h5", 2, frames(1, 2), {});
  EXPECT_NE(x.find("a&amp;b&lt;c&gt;.h5:/xdmf/frame0/position"), std::string::npos);
  EXPECT_EQ(x.find("a&b"), std::string::npos);
}

}  // namespace
}  // namespace gd::test
