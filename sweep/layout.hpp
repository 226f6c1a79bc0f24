#pragma once
// Where everything of a sweep lives in its directory (docs/sweep.md, "The sweep directory"):
//
//   manifest.tsv            the plan; written once, checked by every later run on the directory
//   base.toml               the resolved base config, to name the key when a later sweep differs
//   beds/b0003.h5           settled beds, shared by every replica that starts from them
//   checkpoints/<id>.h5     the last checkpoint of a bed being settled or a replica being dragged
//   results/r0012.h5        one result per finished replica
//   failed/r0012.txt        the one-line message of a replica that failed
//   locks/<id>.lock         held while a process settles a bed or runs a replica
//   journal/<host>.<pid>.log  what each process did, appended as it happened
//   results.csv, results.h5 the results table (graindrag aggregate)
//   logs/                   the output of batch jobs (sweep/slurm/submit.sh); graindrag does not write it
#include <filesystem>
#include <string>

namespace gd::sweep {

class Layout {
 public:
  explicit Layout(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }

  std::filesystem::path manifest() const { return dir_ / "manifest.tsv"; }
  std::filesystem::path base() const { return dir_ / "base.toml"; }
  std::filesystem::path bed(const std::string& id) const { return dir_ / "beds" / (id + ".h5"); }
  std::filesystem::path checkpoint(const std::string& id) const { return dir_ / "checkpoints" / (id + ".h5"); }
  std::filesystem::path result(const std::string& id) const { return dir_ / "results" / (id + ".h5"); }
  std::filesystem::path failure(const std::string& id) const { return dir_ / "failed" / (id + ".txt"); }
  std::filesystem::path lock(const std::string& id) const { return dir_ / "locks" / (id + ".lock"); }
  std::filesystem::path journal() const { return dir_ / "journal"; }
  std::filesystem::path table_csv() const { return dir_ / "results.csv"; }
  std::filesystem::path table_h5() const { return dir_ / "results.h5"; }
  std::filesystem::path logs() const { return dir_ / "logs"; }

  void create_directories() const;
  // True when the directory holds something a sweep does not write (so it is not one of ours).
  bool has_foreign_entries() const;
  // Removes what killed writers left of the directory's own files (manifest, base, tables): their temporaries
  // whose writer is no longer running (another process may be writing the same file meanwhile).
  void remove_dead_writers_temporaries() const;

 private:
  std::filesystem::path dir_;
};

// Removes what killed writers of `target` left behind (io::write_atomically's ".<name>.tmp.*" files). Only
// the holder of the target's lock may call it: nobody else writes that target meanwhile.
void remove_stale_temporaries(const std::filesystem::path& target);

}  // namespace gd::sweep
