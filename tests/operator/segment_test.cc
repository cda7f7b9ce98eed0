#include "clever/operator/segment.h"

#include <gtest/gtest.h>

#include <string>

#include "clever/core/error.h"
#include "clever/operator/virtual_operator.h"

namespace clever::op {
namespace {

// Expects `f` to throw an InputError whose key is `key` and whose message contains `bound`.
template <typename F>
void ExpectInputError(F&& f, const std::string& key, const std::string& bound) {
  try {
    f();
    ADD_FAILURE() << "no error for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(bound), std::string::npos) << e.what();
  }
}

Segment Lead() {
  Segment s;
  LeadShape lead;
  lead.waypoints = {LeadWaypoint{0.5, 0.0, 0.8, 0.0}};
  s.shape = lead;
  return s;
}

TEST(Segment, ValidateNamesTheSegmentTheShapeAndTheField) {
  Timeline t;
  t.segments = {Segment{}, Lead()};
  std::get<LeadShape>(t.segments[1].shape).force_limit_N = 0.0;
  ExpectInputError([&] { t.Validate(); }, "timeline.segments[1].lead.force_limit_N", "> 0");
}

TEST(Segment, RejectsANonPositiveDuration) {
  Segment s;
  s.duration_s = 0.0;
  ExpectInputError([&] { s.Validate(); }, "segment.duration_s", "> 0");
}

TEST(Segment, RejectsALeadWithoutWaypoints) {
  Segment s = Lead();
  std::get<LeadShape>(s.shape).waypoints.clear();
  ExpectInputError([&] { s.Validate(); }, "segment.lead.waypoints", "at least one");
}

TEST(Segment, RejectsALeadGivenInAnotherFrameThanWorld) {
  Segment s = Lead();
  s.frame = Frame::kTool;
  ExpectInputError([&] { s.Validate(); }, "segment.frame", "must be world");
}

TEST(Segment, RejectsAReactionDelayOutsideItsBounds) {
  Segment s = Lead();
  std::get<LeadShape>(s.shape).reaction_delay_s = 3.0;
  ExpectInputError([&] { s.Validate(); }, "segment.lead.reaction_delay_s", "[0, 2]");
}

TEST(Segment, RejectsAZigzagWithoutSymbolsOrRepetitions) {
  Segment s;
  ZigzagShape z;
  s.shape = z;
  ExpectInputError([&] { s.Validate(); }, "segment.zigzag.symbols", "at least one");
  z.symbols = {Wrench{}};
  z.repetitions = 0;
  s.shape = z;
  ExpectInputError([&] { s.Validate(); }, "segment.zigzag.repetitions", ">= 1");
}

TEST(Segment, RejectsANonFiniteWrench) {
  Segment s;
  ConstantShape c;
  c.wrench.torque_Nm.y() = std::nan("");
  s.shape = c;
  ExpectInputError([&] { s.Validate(); }, "segment.constant.wrench.torque_Nm", "finite");
}

TEST(Frame, ParsesTheThreeNamesAndRejectsOthersListingThem) {
  EXPECT_EQ(ParseFrame("world"), Frame::kWorld);
  EXPECT_EQ(ParseFrame("platform"), Frame::kPlatform);
  EXPECT_EQ(ParseFrame("tool"), Frame::kTool);
  EXPECT_STREQ(FrameName(Frame::kTool), "tool");
  ExpectInputError([] { ParseFrame("sensor"); }, "frame", "world, platform or tool");
}

TEST(VirtualOperatorParams, RejectsASegmentShorterThanOneTick) {
  VirtualOperator::Params p;
  p.dt_s = 0.01;
  Segment s;
  s.duration_s = 0.004;  // rounds to 0 ticks
  p.timeline.segments = {s};
  ExpectInputError([&] { p.Validate(); }, "timeline.segments[0].duration_s", "at least one tick");
}

TEST(VirtualOperatorParams, RejectsAZigzagPatternLongerThanItsSegment) {
  VirtualOperator::Params p;
  Segment s;
  ZigzagShape z;
  z.symbols = {Wrench{}, Wrench{}};
  z.rise_s = 0.1;
  z.symbol_duration_s = 0.3;
  z.pause_s = 0.1;
  s.shape = z;
  s.duration_s = 1.0;  // pattern: 1 * 2 * (0.2 + 0.3 + 0.1) = 1.2 s
  p.timeline.segments = {s};
  ExpectInputError([&] { p.Validate(); }, "timeline.segments[0].duration_s", "1.2 s");
}

TEST(VirtualOperatorParams, RejectsASineAboveHalfTheTickRate) {
  VirtualOperator::Params p;
  p.dt_s = 0.002;
  Segment s;
  SineShape sine;
  sine.frequency_hz = 300.0;
  s.shape = sine;
  p.timeline.segments = {s};
  ExpectInputError([&] { p.Validate(); }, "timeline.segments[0].sine.frequency_hz", "250 Hz");
}

TEST(VirtualOperatorParams, RejectsATremorBandwidthAboveHalfTheTickRate) {
  VirtualOperator::Params p;
  p.tremor.bandwidth_hz = 600.0;
  ExpectInputError([&] { VirtualOperator op(p, 1); }, "tremor.bandwidth_hz", "500");
}

}  // namespace
}  // namespace clever::op
