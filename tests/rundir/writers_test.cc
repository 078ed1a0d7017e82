// The run-directory writers: CSV at full precision, JUnit XML of checks.
#include "rundir/csv_writer.h"
#include "reports/junit_report.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <functional>
#include <sstream>

namespace swellcheck::rundir
{
  TEST(CsvWriter, WritesDoublesThatReadBackBitForBit)
  {
    std::ostringstream out;
    CsvWriter          csv(out, {"model", "t", "x"});
    const double       value = std::nextafter(0.1, 1.0);
    csv.row({"fe", 1.0 / 3.0, value});
    std::istringstream in(out.str());
    std::string        header, line;
    std::getline(in, header);
    std::getline(in, line);
    EXPECT_EQ(header, "model,t,x");
    const auto last = line.rfind(',');
    EXPECT_EQ(std::stod(line.substr(last + 1)), value);
    EXPECT_EQ(line.substr(0, 3), "fe,");
    EXPECT_THROW(csv.row({1.0}), std::logic_error);
    EXPECT_THROW(csv.row({"a,b", 1.0, 2.0}), std::logic_error);
  }

  TEST(JunitReport, ListsEveryCheckAndMarksFailures)
  {
    using compare::make_check;
    using compare::ToleranceKind;
    const std::vector<reports::SceneChecks> scenes = {
      {"paper-swelling",
       {make_check("radius <error>", 0.01, 0.0, 0.02, ToleranceKind::at_most, "R & R0"),
        make_check("strength.ratio", 9.0, 4.3, 1.0, ToleranceKind::absolute, "paper")}},
      {"paper-shrinkage", {make_check("x", 1.0, 1.0, 0.0, ToleranceKind::absolute, ""), [] {
         auto c     = make_check("sample.solid_fraction", 0.84, 0.89, 0.02, ToleranceKind::absolute, "why");
         c.advisory = true;
         return c;
       }()}}};
    std::ostringstream out;
    reports::write_junit_report(out, scenes);
    const std::string xml = out.str();
    EXPECT_NE(xml.find("<testsuites name=\"swellcheck\" tests=\"4\" failures=\"1\" skipped=\"1\">"),
              std::string::npos)
      << xml;
    EXPECT_NE(xml.find("name=\"radius &lt;error&gt;\""), std::string::npos);
    EXPECT_NE(xml.find("<failure message=\"value 9, reference 4.2999999999999998, tolerance 1 "
                       "(absolute)\">paper</failure>"),
              std::string::npos)
      << xml;
    EXPECT_EQ(xml.find("<failure", xml.find("paper-shrinkage")), std::string::npos);
    // A failing advisory check is skipped, with its reason, not failed.
    EXPECT_NE(xml.find("<skipped message=\"advisory, not in the verdict: value 0.83999999999999997"),
              std::string::npos)
      << xml;
  }
} // namespace swellcheck::rundir

#include "rundir/csv_reader.h"
#include "rundir/dem_files.h"
#include "rundir/errors.h"

namespace swellcheck::rundir
{
  namespace
  {
    std::string message_of(const std::function<void()> &f)
    {
      try
        {
          f();
        }
      catch (const InputError &error)
        {
          return error.what();
        }
      return "";
    }
  } // namespace

  TEST(CsvTable, ReadsWhatTheWriterWrote)
  {
    std::ostringstream out;
    CsvWriter          csv(out, {"id", "x"});
    csv.row({7u, 0.1});
    csv.row({9u, -1e-300});
    const CsvTable table(out.str(), "p.csv");
    table.require_columns({"id", "x"});
    ASSERT_EQ(table.rows(), 2u);
    EXPECT_EQ(table.unsigned_integer(1, "id"), 9u);
    EXPECT_EQ(table.number(0, "x"), 0.1);
    EXPECT_EQ(table.number(1, "x"), -1e-300);
  }

  TEST(CsvTable, BadFilesGiveMessagesNamingFileLineAndColumn)
  {
    EXPECT_NE(message_of([] { CsvTable("id,x\n1,2\n", "p.csv").require_columns({"id", "D"}); })
                .find("p.csv: missing column(s) D"),
              std::string::npos);
    EXPECT_NE(message_of([] { CsvTable("id,x\n1,2\n3\n", "p.csv"); }).find("p.csv: line 3: 1 values"),
              std::string::npos);
    EXPECT_NE(message_of([] { CsvTable("id,x\n1,abc\n", "p.csv").number(0, "x"); })
                .find("p.csv: line 2, column x: 'abc' is not a finite number"),
              std::string::npos);
    EXPECT_NE(message_of([] { CsvTable("id,x\n-1,2\n", "p.csv").unsigned_integer(0, "id"); })
                .find("not a non-negative integer"),
              std::string::npos);
    EXPECT_NE(message_of([] { CsvTable("", "p.csv"); }).find("p.csv: empty"), std::string::npos);
    EXPECT_NE(message_of([] { CsvTable::read("/nonexistent/p.csv"); }).find("cannot be read"),
              std::string::npos);
  }

  TEST(CsvTable, CrlfLinesAndAByteOrderMarkReadAsPlainOnes)
  {
    // On main before this test a CRLF header kept its '\r' ("missing
    // column(s) D") and a BOM hid the first column ("missing column id").
    for (const std::string &text : {std::string("id,D\r\n7,1.5\r\n"), std::string("\xEF\xBB\xBFid,D\n7,1.5\n")})
      {
        const CsvTable table(text, "p.csv");
        table.require_columns({"id", "D"});
        EXPECT_EQ(table.unsigned_integer(0, "id"), 7u);
        EXPECT_EQ(table.number(0, "D"), 1.5);
      }
  }

  TEST(CsvTable, AMessageQuotesBadBytesReadablyAndADirectoryIsNotAFile)
  {
    // A NUL byte in a value cut the message short; a directory read as an
    // empty file.
    const std::string cell("1\0" "2", 3);
    const std::string message =
      message_of([&] { CsvTable("id,x\n1," + cell + "\n", "p.csv").number(0, "x"); });
    EXPECT_EQ(message.find('\0'), std::string::npos);
    EXPECT_NE(message.find("is not a finite number"), std::string::npos) << message;
    EXPECT_NE(message.find("'1\\x002'"), std::string::npos) << message;
    EXPECT_NE(message_of([] { CsvTable::read("/tmp"); }).find("/tmp: not a regular file"), std::string::npos);
  }

  TEST(CsvTable, CellsAreCutAsTheWriterJoinsThemAndLinesCountBlankOnes)
  {
    // The table keeps its text and finds a row's cells when asked: empty
    // cells (inner and trailing), a last line without its newline, and a
    // blank line inside, whose data rows report their file lines (the
    // table had counted row + 2, wrong after a blank line).
    const CsvTable table("a,b,c\n1,,3\n\n4,5,\n7,8,9", "t.csv");
    ASSERT_EQ(table.rows(), 3u);
    EXPECT_EQ(table.text(0, "a"), "1");
    EXPECT_EQ(table.text(0, "b"), "");
    EXPECT_EQ(table.number(0, "c"), 3.0);
    EXPECT_EQ(table.text(1, "c"), "");
    EXPECT_EQ(table.unsigned_integer(2, "c"), 9u);
    EXPECT_EQ(table.line(0), 2u);
    EXPECT_EQ(table.line(1), 4u);
    EXPECT_EQ(table.line(2), 5u);
    EXPECT_NE(message_of([&] { table.number(1, "c"); }).find("t.csv: line 4, column c: '' is not a finite number"),
              std::string::npos)
      << message_of([&] { table.number(1, "c"); });
    // A long cell (past the reader's on-stack copy) reads the same.
    const std::string digits = "0." + std::string(100, '1');
    EXPECT_EQ(CsvTable("x\n" + digits + "\n", "l.csv").number(0, "x"), std::strtod(digits.c_str(), nullptr));
  }

  TEST(DemVtu, ThePvdRecordCarriesNoWallClockDate)
  {
    // deal.II stamps it with the date and time, so two identical runs
    // wrote different files.
    std::ostringstream out;
    write_pvd(out, {{0.0, "snapshots/a.vtu"}, {1.5, "snapshots/b.vtu"}});
    const std::string text = out.str();
    EXPECT_EQ(text.find("library on "), std::string::npos) << text;
    EXPECT_NE(text.find("snapshots/b.vtu"), std::string::npos);
    EXPECT_NE(text.find("timestep=\"1.5\""), std::string::npos) << text;
  }
} // namespace swellcheck::rundir
