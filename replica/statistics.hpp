#pragma once
// Mean and standard error: of independent samples (replicas), and of a correlated series by block averaging
// (Flyvbjerg & Petersen 1989).
#include <span>

namespace gd::replica {

struct MeanSem {
  double mean = 0.0;
  double sem = 0.0;
  int level = 0;  // blocking level used: blocks of 2^level samples
};

// Of independent samples: the mean, and the standard deviation over sqrt(n); NaN where undefined (no sample,
// or the sem of one).
MeanSem mean_sem(std::span<const double> samples);

// The series is halved repeatedly (neighbouring samples averaged); at each level the naive standard error
// of the block means is computed. Samples closer than the correlation time make the naive error too small;
// it grows with the level until the blocks are longer than the correlation time, then stays flat. The
// estimate is the first level whose successor does not exceed it by more than its own uncertainty
// sem_k / sqrt(2 (n_k - 1)), among levels with at least 16 blocks; without such a plateau, the largest
// estimate among levels with at least 8 blocks (docs/model.md, "Error bars").
MeanSem block_average(std::span<const double> samples);

}  // namespace gd::replica
