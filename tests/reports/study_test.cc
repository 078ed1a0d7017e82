// `swellcheck study work-precision` (its continuum part): every setting
// runs, the adaptive ones keep their error within their tolerance, and the
// page holds its two charts.
#include "reports/csv_reader.h"
#include "reports/errors.h"

#include "test_support.h"

#include <gtest/gtest.h>

namespace swellcheck::reports
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(Study, WorkPrecisionContinuumPart)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"study", "work-precision", "--out", dir.path().string()});
    // The DEM part is not built yet: the study says so with status 3.
    EXPECT_EQ(result.status, exit_status::not_built_yet) << result.err;
    EXPECT_NE(result.err.find("DEM part is not built yet"), std::string::npos) << result.err;
    const auto table = CsvTable::read(dir / "study/work-precision/continuum.csv");
    ASSERT_EQ(table.rows(), 20u);
    std::size_t adaptive = 0;
    for (std::size_t r = 0; r < table.rows(); ++r)
      {
        EXPECT_EQ(table.number(r, "failed"), 0.0) << table.text(r, "method");
        if (table.text(r, "method").rfind("mesh sweep", 0) == 0)
          continue;
        ++adaptive;
        // Adaptive error control at rtol keeps the global error of this
        // smooth problem within ten times rtol (SUNDIALS controls the local
        // error; the helper's convergence tests measured below rtol).
        EXPECT_LE(table.number(r, "R_error"), 10.0 * table.number(r, "rtol"))
          << table.text(r, "method") << " rtol " << table.number(r, "rtol");
      }
    EXPECT_EQ(adaptive, 12u);
    const std::string html = read_file(dir / "study/work-precision/index.html");
    std::size_t       svgs = 0;
    for (auto at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
      ++svgs;
    EXPECT_EQ(svgs, 2u);
    EXPECT_NE(html.find("The cheapest setting reaching"), std::string::npos);
  }
} // namespace swellcheck::reports
