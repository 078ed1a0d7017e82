// The command line: every subcommand of DESIGN.md section 3 with --help,
// --version with the libraries' versions, and clear exit statuses.
#include "rundir/errors.h"

#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace swellcheck::app
{
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(CommandLine, EverySubcommandHasHelp)
  {
    for (const auto *command :
         {"params", "prepare", "dem", "continuum", "compare", "report", "verify", "study"})
      {
        const auto result = run_swellcheck({command, "--help"});
        EXPECT_EQ(result.status, rundir::exit_status::success) << command;
        EXPECT_NE(result.out.find(std::string("swellcheck ") + command), std::string::npos)
          << result.out;
      }
    const auto top = run_swellcheck({"--help"});
    EXPECT_EQ(top.status, rundir::exit_status::success);
    for (const auto *scene :
         {"paper-swelling", "paper-shrinkage", "single-particle", "uniform", "small-swelling"})
      EXPECT_NE(top.out.find(scene), std::string::npos) << scene;
  }

  TEST(CommandLine, VersionNamesTheLibraries)
  {
    const auto result = run_swellcheck({"--version"});
    EXPECT_EQ(result.status, rundir::exit_status::success);
    for (const auto *word : {"swellcheck 0.", "deal.II   9.", "SUNDIALS  6.", "GSL       2.",
                             "Eigen     3."})
      EXPECT_NE(result.out.find(word), std::string::npos) << result.out;
    // The commit: twelve hex digits, or "unknown" outside a git checkout.
    const auto open = result.out.find('(');
    ASSERT_NE(open, std::string::npos);
    const auto commit = result.out.substr(open + 1, 12);
    EXPECT_TRUE(commit.find_first_not_of("0123456789abcdef") == std::string::npos ||
                commit.rfind("unknown", 0) == 0)
      << commit;
  }

  TEST(CommandLine, UsageErrorsExitWithTwo)
  {
    EXPECT_EQ(run_swellcheck({}).status, rundir::exit_status::bad_input);
    EXPECT_EQ(run_swellcheck({"frobnicate"}).status, rundir::exit_status::bad_input);
    EXPECT_EQ(run_swellcheck({"params"}).status, rundir::exit_status::bad_input);
    EXPECT_EQ(run_swellcheck({"params", "paper-swelling", "--format", "xml"}).status,
              rundir::exit_status::bad_input);
    EXPECT_EQ(run_swellcheck({"study", "everything"}).status, rundir::exit_status::bad_input);
  }

  TEST(CommandLine, CompareOfAMissingRunIsBadInput)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"compare", (dir / "absent").string()});
    EXPECT_EQ(result.status, rundir::exit_status::bad_input);
    EXPECT_NE(result.err.find("absent"), std::string::npos) << result.err;
  }
} // namespace swellcheck::app
