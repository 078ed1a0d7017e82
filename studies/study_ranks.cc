#include "studies/study_ranks.h"

#include <mpi.h>

#include <cstdlib>
#include <string>

namespace swellcheck::studies
{
  namespace
  {
    int launched_size()
    {
      for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
        if (const char *value = std::getenv(name))
          return std::atoi(value);
      return std::getenv("PMIX_RANK") ? 2 : 1; // PMIx without a size: let MPI say
    }

    void finalise()
    {
      int finalised = 0;
      MPI_Finalized(&finalised);
      if (!finalised)
        MPI_Finalize();
    }
  } // namespace

  StudyRanks study_ranks()
  {
    static const StudyRanks ranks = [] {
      StudyRanks r;
      if (launched_size() <= 1)
        return r;
      int initialised = 0;
      MPI_Initialized(&initialised);
      if (!initialised)
        {
          MPI_Init(nullptr, nullptr);
          std::atexit(finalise);
        }
      MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
      MPI_Comm_size(MPI_COMM_WORLD, &r.size);
      return r;
    }();
    return ranks;
  }

  void wait_for_every_rank()
  {
    if (study_ranks().size > 1)
      MPI_Barrier(MPI_COMM_WORLD);
  }

  bool all_ranks(const bool value)
  {
    if (study_ranks().size == 1)
      return value;
    int mine = value ? 1 : 0, all = 0;
    MPI_Reduce(&mine, &all, 1, MPI_INT, MPI_LAND, 0, MPI_COMM_WORLD);
    return all != 0;
  }
} // namespace swellcheck::studies
