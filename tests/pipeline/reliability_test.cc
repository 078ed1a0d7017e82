// Reruns never leave a stale verdict; scene files are refused before a
// parser sees them when they are not text, loop through includes, set a
// key twice or would name a run outside DIR.
#include "tests/test_support.h"

#include "rundir/errors.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

namespace swellcheck::pipeline
{
  namespace
  {
    namespace fs = std::filesystem;
    using testing::read_file;
    using testing::run_swellcheck;
    using testing::ScratchDirectory;

    // A pid no process has: above the kernel's largest (4194304 at most).
    constexpr const char *gone_pid = "4194999";
  } // namespace

  TEST(Reliability, AStageThatStartsRemovesEveryVerdictOfTheEarlierRun)
  {
    // On main before this test DIR/index.html ("every scene passed"),
    // DIR/checks.xml and SCENE/report/index.html stayed beside the new
    // partial results, and temporaries of a killed run stayed for ever.
    const ScratchDirectory dir;
    const auto             runs = dir / "runs";
    ASSERT_EQ(run_swellcheck({"verify", "small-swelling", "--out", runs.string()}).status, 0);
    for (const auto *file : {"index.html", "checks.xml", "small-swelling/summary.json",
                             "small-swelling/report/index.html"})
      ASSERT_TRUE(fs::exists(runs / file)) << file;
    // A killed run's temporaries, and one of a live process (this test's).
    const std::string live = std::to_string(::getpid());
    for (const auto &name : {std::string("small-swelling/dem/series.csv.tmp.") + gone_pid,
                             std::string("index.html.tmp.") + gone_pid,
                             "small-swelling/dem/breaks.csv.tmp." + live})
      std::ofstream(runs / name) << "partial";

    // Any stage of the scene starting again: here the continuum, which is quick.
    ASSERT_EQ(run_swellcheck({"continuum", "small-swelling", "--out", runs.string()}).status, 0);
    for (const auto *file : {"index.html", "checks.xml", "small-swelling/summary.json",
                             "small-swelling/report/index.html"})
      EXPECT_FALSE(fs::exists(runs / file)) << file << " still states the old verdict";
    EXPECT_FALSE(fs::exists(runs / ("small-swelling/dem/series.csv.tmp." + std::string(gone_pid))));
    EXPECT_FALSE(fs::exists(runs / ("index.html.tmp." + std::string(gone_pid))));
    EXPECT_TRUE(fs::exists(runs / ("small-swelling/dem/breaks.csv.tmp." + live)))
      << "a live process's temporary was removed";
    // The pages come back from the results: `report DIR` rewrites them.
    ASSERT_EQ(run_swellcheck({"compare", (runs / "small-swelling").string()}).status, 0);
    ASSERT_EQ(run_swellcheck({"report", runs.string()}).status, 0);
    EXPECT_TRUE(fs::exists(runs / "index.html"));
    EXPECT_TRUE(fs::exists(runs / "checks.xml"));
  }

  TEST(Reliability, AUsersOwnIndexAndChecksInDirAreLeftAlone)
  {
    const ScratchDirectory dir;
    const auto             runs = dir / "runs";
    fs::create_directories(runs);
    std::ofstream(runs / "index.html") << "<html><body>my notes</body></html>\n";
    std::ofstream(runs / "checks.xml") << "<testsuites name=\"mine\"></testsuites>\n";
    ASSERT_EQ(run_swellcheck({"continuum", "small-swelling", "--out", runs.string()}).status, 0);
    EXPECT_EQ(read_file(runs / "index.html"), "<html><body>my notes</body></html>\n");
    EXPECT_TRUE(fs::exists(runs / "checks.xml"));
  }

  TEST(Reliability, ARunNameMustStayInsideDirAndBeUnique)
  {
    // On main before this test a scene file named "...prm" (stem "..")
    // wrote its run into DIR's parent, and two files of one stem from two
    // folders overwrote each other's run and exited 0.
    const ScratchDirectory dir;
    const auto scene = dir.write("...prm", "subsection Sample\n  set particles = 300\nend\n");
    const auto up    = run_swellcheck({"continuum", scene.string(), "--out", (dir / "runs").string()});
    EXPECT_EQ(up.status, rundir::exit_status::bad_input);
    EXPECT_NE(up.err.find("cannot name a run directory inside DIR"), std::string::npos) << up.err;
    EXPECT_FALSE(fs::exists(dir / "used.prm"));

    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    const auto a = dir.write("a/twin.prm", "subsection Sample\n  set particles = 300\nend\n");
    const auto b = dir.write("b/twin.prm", "subsection Sample\n  set particles = 301\nend\n");
    const auto twins = run_swellcheck({"verify", a.string(), b.string(), "--out", (dir / "runs").string()});
    EXPECT_EQ(twins.status, rundir::exit_status::bad_input);
    EXPECT_NE(twins.err.find("would both write"), std::string::npos) << twins.err;
    EXPECT_FALSE(fs::exists(dir / "runs/twin"));
  }

  TEST(Reliability, SceneFilesThatAreNotTextOrLoopAreRefusedInOneLine)
  {
    // On main before this test a self-including scene overflowed the stack
    // (exit 139), and including /dev/zero read for 13 s.
    const ScratchDirectory dir;
    const auto self = dir / "self.prm";
    dir.write("self.prm", "include " + self.string() + "\n");
    dir.write("zero.prm", "include /dev/zero\n");
    dir.write("nul.prm", std::string("subsection Sample\n  set particles = 3\0\nend\n", 43));
    dir.write("twice.prm", "subsection Sample\n  set particles = 300\n  set particles = 400\nend\n");
    dir.write("twice.json", "{\"Sample\": {\"particles\": 300, \"particles\": 400}}");
    dir.write("big.prm", std::string((1 << 20) + 10, '#'));
    const std::vector<std::pair<std::string, std::string>> refused = {
      {"self.prm", "include loop"},
      {"zero.prm", "/dev/zero (included by"},
      {"nul.prm", "line 2 holds the byte 0x00"},
      {"twice.prm", "Sample/particles is set twice in this file (first at line 2)"},
      {"twice.json", "the key 'particles' appears twice"},
      {"big.prm", "a scene file is at most"}};
    for (const auto &[file, words] : refused)
      {
        const auto result = run_swellcheck({"params", (dir / file).string()});
        EXPECT_EQ(result.status, rundir::exit_status::bad_input) << file;
        EXPECT_NE(result.err.find(words), std::string::npos) << file << ": " << result.err;
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
      }
  }

  TEST(Reliability, ABomAndCrlfReadAsThePlainFileAndIncludedErrorsNameTheirFile)
  {
    const ScratchDirectory dir;
    dir.write("plain.prm", "subsection Sample\n  set particles = 333\nend\n");
    dir.write("windows.prm", "\xEF\xBB\xBFsubsection Sample\r\n  set particles = 333\r\nend\r\n");
    const auto plain   = run_swellcheck({"params", (dir / "plain.prm").string()});
    const auto windows = run_swellcheck({"params", (dir / "windows.prm").string()});
    ASSERT_EQ(plain.status, 0) << plain.err;
    ASSERT_EQ(windows.status, 0) << windows.err;
    EXPECT_NE(windows.out.find("set particles"), std::string::npos);
    // The printed scene names its source; the parameters are the same.
    const auto body = [](const std::string &text) { return text.substr(text.find('\n')); };
    EXPECT_EQ(body(plain.out), body(windows.out));

    // An error in an included file names that file and its own line, and
    // a key set again after an include overrides it (the later one wins).
    const auto bad = dir.write("bad.prm", "subsection Sample\n  set particles = 300\n  set seed = x\nend\n");
    dir.write("outer.prm", "include " + bad.string() + "\n");
    const auto located = run_swellcheck({"params", (dir / "outer.prm").string()});
    EXPECT_EQ(located.status, rundir::exit_status::bad_input);
    EXPECT_NE(located.err.find(bad.string() + " (included by "), std::string::npos) << located.err;
    EXPECT_NE(located.err.find("line 3"), std::string::npos) << located.err;
    dir.write("base.prm", "subsection Sample\n  set particles = 300\nend\n");
    dir.write("override.prm", "include " + (dir / "base.prm").string() +
                                "\nsubsection Sample\n  set particles = 444\nend\n");
    const auto overridden = run_swellcheck({"params", (dir / "override.prm").string()});
    ASSERT_EQ(overridden.status, 0) << overridden.err;
    EXPECT_NE(overridden.out.find("set particles"), std::string::npos);
    EXPECT_NE(overridden.out.find("444"), std::string::npos);
  }

  TEST(Reliability, AnUnusableOutIsRefusedInWordsBeforeAnythingIsWritten)
  {
    // On main before this test: exit 1 and raw filesystem text.
    const ScratchDirectory dir;
    const auto             file = dir.write("a-file", "x");
    for (const auto &[out, words] :
         std::vector<std::pair<std::string, std::string>>{{file.string(), "exists and is not a directory"},
                                                          {(file / "sub").string(), "cannot be made"},
                                                          {"/proc/swellcheck-test", "cannot be made"}})
      for (const auto *command : {"continuum", "verify"})
        {
          const auto result = run_swellcheck({command, "small-swelling", "--out", out});
          EXPECT_EQ(result.status, rundir::exit_status::bad_input) << command << " " << out;
          EXPECT_NE(result.err.find("--out " + out + ": " + words), std::string::npos) << result.err;
        }
  }
} // namespace swellcheck::pipeline
