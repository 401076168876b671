#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lune_cases.hpp"

// `regolith reproduce` under an MPI launcher (mpirun, mpiexec, Slurm's srun): the beds and cases
// are farmed over the ranks. Rank 0 keeps the queue and hands out one case at a time to every
// rank that asks, itself included; each rank runs its case as a child `regolith` process (the
// same one `--jobs` starts, so the bits are the same), on OMP_NUM_THREADS threads or, unset, its
// share of its node's cores. A case whose process dies is reported as failed with its log while
// the other ranks go on; a rerun resumes it from its checkpoint. SIGINT/SIGTERM make every
// rank's case checkpoint (exit status 3). docs/cluster.md has the rules and examples.

namespace regolith::app {

/// Whether an MPI launcher started this process with more than one rank (its environment says
/// so: Open MPI's, PMI's, PMIx's or Slurm's variables). One rank, or none, runs as without MPI.
bool launched_by_mpi();

/// MPI_Init on construction (when the build has MPI; else an InputError saying so), MPI_Finalize
/// on finalize() or destruction.
class MpiWorld {
 public:
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this node (MPI_COMM_TYPE_SHARED), to share its cores.
  int node_size() const { return node_size_; }

  /// Runs `work` on rank 0 and tells every rank whether it threw: rank 0 rethrows, the others
  /// end quietly (CLI exit status 0), so a config error is reported once, before any rank works.
  void on_rank0_or_stop(const std::function<void()>& work);
  /// Rank 0's `text` on every rank.
  std::string broadcast(const std::string& text);
  /// Runs the cases over the ranks (above). Every rank returns once all are done; rank 0 then
  /// throws InputError listing the failed cases, or exit status 3 if any stopped; the others
  /// end quietly when it does.
  void run_cases(const std::vector<LuneCase>& cases, const BatchOptions& options);
  void finalize();

 private:
  int rank_ = 0, size_ = 1, node_size_ = 1;
  bool finalized_ = true;
};

}  // namespace regolith::app
