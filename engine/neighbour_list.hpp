#pragma once
// Verlet lists with a skin, built from a cell list: for every grain, all grains within a_i + a_j + skin
// (a full list: each pair appears twice, once from each side, so every grain sums its own forces and no
// two grains ever write the same memory); and the grains within R + a + skin of the intruder centre.
// Valid until some grain or the intruder has moved half the skin.
#include <cstdint>
#include <vector>

#include "engine/aligned.hpp"
#include "engine/cell_list.hpp"
#include "engine/executor.hpp"
#include "engine/intruder.hpp"
#include "engine/particles.hpp"

namespace gd {

struct Motion {
  double max_d2 = 0.0;  // largest squared displacement of a grain since the last build
  double sum_d2 = 0.0;  // their sum: not finite once a position is not
  double intruder_d2 = 0.0;
};

class NeighbourList {
 public:
  explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

  // Each grain's neighbours in the order of the cells (row by row) and, within a cell, by Particles::id;
  // the intruder's candidates by id. So the lists, hence the order in which every force is summed, do not
  // depend on the order of the grains in memory: reordering them (System's sort) leaves every trajectory
  // bit for bit unchanged. The ids must be a permutation of 0 .. n-1 (as Particles::add makes them). The
  // grains' searches are independent: exec runs them in pieces (the list does not depend on how many).
  // The candidates are tested in vectors (engine/search_simd.cpp); Search::Reference tests them one by one (the
  // scalar reference of that kernel: the same lists).
  enum class Search { Simd, Reference };
  // Which grains are searched. Scope::Partial searches only the grains whose list may have changed since the last
  // build and keeps every other list, which is then exactly what its search would give: none of its neighbours
  // changed cells or left the cells of its stencil (the 3 x 3 cells its search reads), no grain entered them within
  // reach (one that entered out of reach joins its candidates), and no candidate can have crossed the cut, since the
  // grain's slack (how far its candidates were from the cut at its search) is more than what the grain and the
  // farthest-moved grain of its stencil have moved since, summed over the builds. So the lists are those of
  // Scope::All, to the entry; only the cost differs: in a drag only the grains around the intruder, and the few whose
  // candidates sit at the cut, are searched (sleepers do not move at all). It searches everything at the first build,
  // after a change of the grains or of the grid's cells, or when most lists are due.
  enum class Scope { All, Partial };
  void build(const Particles& p, const Intruder* intruder, Executor& exec, Search search = Search::Simd,
             Scope scope = Scope::All);
  void build(const Particles& p, const Intruder* intruder, Search search = Search::Simd, Scope scope = Scope::All) {
    SerialExecutor serial;
    build(p, intruder, serial, search, scope);
  }
  Motion motion(const Particles& p, const Intruder* intruder) const;
  // The grains were reordered (Particles::permute(order)): the same lists, in the new slots, exactly as a
  // build would make them (they are ordered by id), at the cost of a copy (in pieces on exec).
  void renumber(const std::vector<std::uint32_t>& order, Executor& exec);
  bool stale(const Motion& m) const {
    const double h = 0.5 * skin_;
    return m.max_d2 > h * h || m.intruder_d2 > h * h;
  }

  double skin() const { return skin_; }
  std::size_t builds() const { return builds_; }
  std::size_t searched() const { return searched_; }  // grains searched at the last build
  // How many times the lists changed (builds and renumberings), and, when the last change was a partial build, the
  // slots of the grains it searched, in slot order: every other list is as it was at change changes() - 1 (null
  // otherwise). What mirrors the lists (LaneList) then redoes only those grains'.
  std::size_t changes() const { return changes_; }
  const std::vector<std::uint32_t>* searched_last() const { return last_partial_ ? &redo_ : nullptr; }
  // Grain i's neighbours: [begin(i), end(i)). Each list is contiguous, but the lists of consecutive grains need not be:
  // a partial build appends the fresh lists and leaves the kept ones where they are (the store is compacted, grain
  // after grain, once more than half of it is stale, and at every full build and sort).
  const std::uint32_t* begin(std::size_t i) const { return neighbours_.data() + start_[i]; }
  const std::uint32_t* end(std::size_t i) const { return neighbours_.data() + start_[i] + count_[i]; }
  std::uint32_t count(std::size_t i) const { return count_[i]; }
  std::size_t grains() const { return count_.size(); }
  std::size_t entries() const { return entries_; }  // in all lists (each pair twice)
  std::size_t stored() const { return neighbours_.size(); }  // entries in the store, the stale ones included
  // Every list, grain after grain, in one array, and where each starts (grains() + 1 offsets): to compare builds.
  struct Flat {
    std::vector<std::uint32_t> offsets, neighbours;
  };
  Flat flat() const;
  const std::vector<std::uint32_t>& intruder_candidates() const { return intruder_candidates_; }  // slots
  const CellList& cells() const { return cells_; }
  // Bytes held: the lists, the cells, and the buffers of the search and of partial builds.
  std::size_t bytes() const;
  // Positions at the last build, to measure motion from.
  const AlignedVector<double>& built_x() const { return x0_; }
  const AlignedVector<double>& built_y() const { return y0_; }
  double intruder_d2(const Intruder* intruder) const;

 private:
  double skin_;
  std::size_t builds_ = 0, searched_ = 0, changes_ = 0;
  bool last_partial_ = false;
  CellList cells_;
  // The neighbours of grains slots[begin .. end) (slots null: grains begin .. end) into out, grain i's count into
  // counts[i] and its slack into slack_[i].
  void search(const Particles& p, const std::uint32_t* slots, std::size_t begin, std::size_t end,
              std::vector<std::uint32_t>& out, std::uint32_t* counts);
  using Pieces = std::vector<std::vector<std::uint32_t>>;
  void order_cells(const Particles& p, Executor& exec);  // the CellOrdered copies of the vector search
  // The searches of grains slots[0 .. m) (null: all m) into pieces, in that order, their counts into counts.
  void search_all(const Particles& p, const std::uint32_t* slots, std::size_t m, Executor& exec, Search how,
                  std::uint32_t* counts, Pieces& pieces);
  // Scope::Partial: the grains whose lists are due (redo_, by slot), or false when a full build is; then the build.
  bool find_due(const Particles& p, Executor& exec);
  void build_partial(const Particles& p, Executor& exec, Search how);

  // The lists: grain i's count_[i] neighbours from neighbours_[start_[i]] on; entries_ of them are live (the rest of
  // neighbours_ is stale: lists a partial build replaced).
  std::vector<std::uint32_t> start_, count_, neighbours_, intruder_candidates_;
  std::size_t entries_ = 0;
  std::vector<std::uint32_t> spare_;  // the compacted lists, before they become neighbours_
  void place_fresh(const std::uint32_t* slots, std::size_t m, Executor& exec);  // pieces_ appended, as lists of slots
  void gather_lists(const std::uint32_t* order, const std::uint32_t* new_slot, std::vector<std::uint32_t>& start,
                    Executor& exec);  // into spare_
  void compact(Executor& exec);
  void take_spare();
  void copy_positions(const Particles& p, Executor& exec);  // into x0_, y0_
  std::vector<std::uint32_t> old_cell_, redo_;  // of Scope::Partial
  Pieces changer_pieces_, due_pieces_;  // per piece of find_due: the grains that changed cells, the due ones
  std::vector<std::uint8_t> due_;
  std::vector<std::uint32_t> extra_;   // find_due: the grains the changers make due
  std::vector<double> cell_moved_, along_x_;  // find_due: per cell
  std::vector<std::vector<double>> share_moved_;  // find_due: per share of the grains after the first, per cell
  // Per slot, in m: a lower bound on the smallest |r - cut| over the candidates at the grain's last search
  // (slack_of, search_simd.hpp), less what has moved since.
  std::vector<double> slack_;
  std::vector<std::uint32_t> slot_of_id_, ids_;  // of build(): the slot of each id, for the ids in slot order ids_
  Pieces pieces_;  // per piece of the search, appended to neighbours_
  AlignedVector<double> cell_x_, cell_y_, cell_radius_;  // the grains in cell order, padded (CellOrdered)
  std::vector<std::uint32_t> cell_slot_;
  AlignedVector<double> x0_, y0_;
  double ix0_ = 0.0, iy0_ = 0.0;
};

}  // namespace gd
