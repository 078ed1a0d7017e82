// Study members over MPI ranks: `mpirun -n K swellcheck study NAME ...`
// shares a study's members out, member k to rank k mod K (deterministic),
// each rank running its own in their own run directories; rank 0 then reads
// every member back from disk (each member's record, study_runs.h) and
// writes the study. The directory must be one that every rank sees (a
// shared file system on a cluster). A member's numbers do not depend on
// the rank that ran it (a run's bits do not depend on its threads), so the
// study is the serial one, bit for bit. Without an MPI launcher in the
// environment there is one rank and MPI is never initialised.
#pragma once

#include <cstddef>

namespace swellcheck::studies
{
  struct StudyRanks
  {
    int rank = 0, size = 1;

    /// Whether member `index` (0-based, in the study's order) is this rank's.
    bool runs(const std::size_t index) const { return int(index % std::size_t(size)) == rank; }
    bool is_root() const { return rank == 0; }
  };

  /// This process's rank among the processes mpirun started (MPI is
  /// initialised on the first call when an MPI launcher's environment says
  /// there are several: OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK), or
  /// {0, 1}. Finalised at exit.
  StudyRanks study_ranks();

  /// Waits for every rank (nothing with one rank).
  void wait_for_every_rank();

  /// The logical AND of `value` over the ranks (rank 0 gets it; with one
  /// rank, `value`).
  bool all_ranks(bool value);
} // namespace swellcheck::studies
