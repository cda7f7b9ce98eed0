#include "clever/operator/recorded_timeline.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/operator/virtual_operator.h"
#include "operator_test_util.h"

namespace clever::op {
namespace {
using testing::AtRest;
using testing::MakeWrench;

const std::string kHeader = std::string(kRecordedTimelineHeader) + "\n";

// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string ParseError(const std::string& text) {
  try {
    ParseRecordedTimeline(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordedTimeline, ReadsRowsAfterCommentsAndTheHeader) {
  const RecordedTimeline t = ParseRecordedTimeline(
      "# from clever view\n" + kHeader + "0,1,2,3,0.1,0.2,0.3\n\n0.5,0,0,0,0,0,0\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].t_s, 0.0);
  EXPECT_EQ(t.rows[0].wrench_W.force_N.y(), 2.0);
  EXPECT_EQ(t.rows[0].wrench_W.torque_Nm.z(), 0.3);
  EXPECT_EQ(t.rows[0].line, 3);
  EXPECT_EQ(t.rows[1].t_s, 0.5);
  EXPECT_EQ(t.rows[1].line, 5);
}

TEST(RecordedTimeline, NamesFileLineAndColumnOfABadNumber) {
  EXPECT_EQ(ParseError(kHeader + "0,1,2,3,0,0,0\n0.1,1,x2,3,0,0,0\n"),
            "t.csv:3: column 3: 'x2' is not a finite number");
  EXPECT_EQ(ParseError(kHeader + "0,1,2,3,0,0,nan\n"),
            "t.csv:2: column 7: 'nan' is not a finite number");
  EXPECT_EQ(ParseError(kHeader + "0,1,,3,0,0,0\n"),
            "t.csv:2: column 3: empty field, expected a number");
}

TEST(RecordedTimeline, RefusesAWrongHeaderAWrongFieldCountAndTimesOutOfOrder) {
  EXPECT_NE(ParseError("t,fx,fy,fz,mx,my,mz\n").find("t.csv:1: column 1: expected the header"),
            std::string::npos);
  EXPECT_EQ(ParseError(""), "t.csv:1: column 1: no header line (empty file)");
  EXPECT_EQ(ParseError(kHeader + "0,1,2,3,0,0\n"),
            "t.csv:2: column 6: expected 7 fields (t_s and 6 wrench components), got 6");
  EXPECT_EQ(ParseError(kHeader + "0.2,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n"),
            "t.csv:3: column 1: time 0.1 s is not after the previous row's 0.20000000000000001 s");
  EXPECT_EQ(ParseError(kHeader + "-1,0,0,0,0,0,0\n"), "t.csv:2: column 1: negative time -1");
}

TEST(RecordedTimeline, ReadsAMissingFileAsBadInputNamingIt) {
  try {
    ReadRecordedTimeline("/nonexistent/timeline.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/timeline.csv"), std::string::npos);
  }
}

TEST(RecordedTimeline, FormatThenParseGivesBackTheSameDoubles) {
  std::vector<RecordedRow> rows(2);
  rows[0].t_s = 0.001;
  rows[0].wrench_W = MakeWrench(0.1, -1.0 / 3.0, 2e-17, 1e300, -0.0, 12.345678901234567);
  rows[1].t_s = 0.123;
  rows[1].wrench_W = MakeWrench(0, 0, 0, 0, 0, 0);
  const RecordedTimeline back =
      ParseRecordedTimeline(FormatRecordedTimeline(rows, "a comment"), "x.csv");
  ASSERT_EQ(back.rows.size(), 2u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back.rows[i].t_s, rows[i].t_s);
    EXPECT_EQ(back.rows[i].wrench_W.force_N, rows[i].wrench_W.force_N);
    EXPECT_EQ(back.rows[i].wrench_W.torque_Nm, rows[i].wrench_W.torque_Nm);
  }
}

// A subnormal wrench component (a hand's force decaying towards zero, 1e-310 N) was written with 17
// digits and then refused on reading ("not a finite number": strtod flags an underflow with ERANGE
// though the double is exact). Numbers too small for a double read as the nearest one; too large
// ones are still refused.
TEST(RecordedTimeline,
     ASubnormalNumberReadsBackAsWrittenAndAnOverflowingOneIsAnErrorNamingTheColumn) {
  std::vector<RecordedRow> rows(1);
  rows[0].wrench_W = MakeWrench(1e-310, -4.9406564584124654e-324, 2.2250738585072009e-308, 0, 0, 0);
  const RecordedTimeline back = ParseRecordedTimeline(FormatRecordedTimeline(rows), "x.csv");
  ASSERT_EQ(back.rows.size(), 1u);
  EXPECT_EQ(back.rows[0].wrench_W.force_N, rows[0].wrench_W.force_N);
  EXPECT_EQ(
      ParseRecordedTimeline(kHeader + "0,1e-400,0,0,0,0,0\n", "t.csv").rows[0].wrench_W.force_N.x(),
      0.0);
  EXPECT_EQ(ParseError(kHeader + "0,1,2,3,0,1e400,0\n"),
            "t.csv:2: column 6: '1e400' is not a finite number");
}

// A time beyond the range of ticks (1e300 s: round(t / dt) does not fit an int64, llround gave
// INT64_MIN) put its row at a negative tick: the wrench applied from the segment's start instead
// of never. Row times are bounded as every scenario time is (1e6 s, core/ticks.h).
TEST(RecordedTimeline, ATimeBeyondTheBoundOfScenarioTimesIsAnErrorNamingTheLine) {
  EXPECT_EQ(ParseRecordedTimeline(kHeader + "1e6,5,0,0,0,0,0\n", "t.csv").rows.size(), 1u);
  EXPECT_EQ(ParseError(kHeader + "0,0,0,0,0,0,0\n1e300,5,0,0,0,0,0\n"),
            "t.csv:3: column 1: time 1e300 s is beyond the 1000000 s every scenario time is "
            "bounded to");
  EXPECT_NE(ParseError(kHeader + "1000000.0001,5,0,0,0,0,0\n").find("t.csv:2: column 1: time"),
            std::string::npos);
}

TEST(TimelineRecorder, KeepsARowOnlyWhereTheWrenchChanges) {
  TimelineRecorder rec(0.001);
  const Wrench zero;
  const Wrench push = MakeWrench(0, 5, 0, 0, 0, 0.5);
  rec.Add(0, zero);
  rec.Add(1, zero);
  rec.Add(2, push);
  rec.Add(3, push);
  rec.Add(4, zero);
  ASSERT_EQ(rec.rows().size(), 3u);
  EXPECT_EQ(rec.rows()[1].t_s, 0.002);
  EXPECT_EQ(rec.rows()[2].t_s, 0.004);
  EXPECT_EQ(rec.last_tick(), 4);
  EXPECT_THROW(rec.Add(4, zero), std::logic_error);
}

// The recorder's rows replayed by a recorded segment give every tick's wrench back exactly, and
// the segment is active only where the wrench is not zero, with no tremor added.
TEST(RecordedSegment, ReplaysEveryRecordedTickExactlyAndIsActiveOnlyWhereItPushes) {
  const double dt = 0.001;
  std::vector<Wrench> per_tick(50);
  for (int k = 10; k < 30; ++k)
    per_tick[static_cast<std::size_t>(k)] = MakeWrench(0.1 * k, -k / 7.0, 0, 0, 0, 1.0 / k);
  TimelineRecorder rec(dt);
  for (int k = 0; k < 50; ++k) rec.Add(k, per_tick[static_cast<std::size_t>(k)]);

  VirtualOperator::Params p;
  p.dt_s = dt;
  p.tremor.force_std_N = 2.0;  // would show if it were added
  Segment seg;
  seg.duration_s = 1.0;
  seg.shape = RecordedShape{RecordedTimeline{"rec.csv", rec.rows()}};
  p.timeline.segments.push_back(seg);
  VirtualOperator op(p, 7);
  for (int k = 0; k < 50; ++k) {
    const Wrench w = op.Step(k, AtRest());
    EXPECT_EQ(w.force_N, per_tick[static_cast<std::size_t>(k)].force_N) << "tick " << k;
    EXPECT_EQ(w.torque_Nm, per_tick[static_cast<std::size_t>(k)].torque_Nm) << "tick " << k;
    EXPECT_EQ(op.active(), k >= 10 && k < 30) << "tick " << k;
  }
}

TEST(RecordedSegment, RefusesTwoRowsOnOneTickNamingTheFileAndLine) {
  VirtualOperator::Params p;
  p.dt_s = 0.001;
  Segment seg;
  seg.shape = RecordedShape{
      ParseRecordedTimeline(kHeader + "0.0101,1,0,0,0,0,0\n0.0102,2,0,0,0,0,0\n", "two.csv")};
  p.timeline.segments.push_back(seg);
  try {
    VirtualOperator op(p, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two.csv:3: column 1: time 0.0102 s falls on tick 10"),
              std::string::npos)
        << e.what();
  }
}

TEST(RecordedSegment, MustBeInTheWorldFrame) {
  Segment seg;
  seg.frame = Frame::kTool;
  seg.shape = RecordedShape{};
  EXPECT_THROW(seg.Validate(), InputError);
}

}  // namespace
}  // namespace clever::op
