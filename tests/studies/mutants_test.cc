// The verdict rejects wrong models: `swellcheck study mutants` on the small
// scene. Every mutant that is not equivalent must fail at least one named
// verification check (or be stopped by the DEM's instability detection),
// and the baseline must pass; the matrix and the page are written.
#include "studies/studies.h"

#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <sstream>

namespace swellcheck::studies
{
  TEST(Mutants, EveryWrongModelIsRejectedByANamedCheck)
  {
    const testing::ScratchDirectory dir;
    std::ostringstream              log;
    const int status = run_mutants_study(dir.path(), log, "small-swelling");
    const auto table = rundir::CsvTable::read(dir / "study/mutants/mutants.csv");
    std::size_t mutants = 0;
    for (std::size_t r = 0; r < table.rows(); ++r)
      {
        const std::string name = table.text(r, "mutant");
        SCOPED_TRACE(name);
        if (name == "baseline")
          {
            EXPECT_EQ(table.number(r, "rejected"), 0.0) << table.text(r, "rejected_by");
            continue;
          }
        if (table.number(r, "equivalent") != 0.0)
          continue;
        ++mutants;
        EXPECT_EQ(table.number(r, "rejected"), 1.0) << log.str();
        EXPECT_FALSE(table.text(r, "rejected_by").empty());
      }
    EXPECT_GE(mutants, 12u);
    EXPECT_EQ(status, rundir::exit_status::success) << log.str();
    EXPECT_GT(rundir::CsvTable::read(dir / "study/mutants/matrix.csv").rows(), mutants);
    EXPECT_NE(testing::read_file(dir / "study/mutants/index.html").find("Mutation score: "),
              std::string::npos);
  }
} // namespace swellcheck::studies
