// libFuzzer target: a recorded operator timeline (operator/recorded_timeline.h, the CSV `clever
// view` records a person's drag into, replayed by a `recorded` operator segment). Reads or is
// refused with clever::InputError; a timeline that reads is formatted and parsed again and must
// come back row for row, bit for bit (the writer's 17 digits), and is compiled into a virtual
// operator at the shipped tick period (0.001 s) as a scenario's segment is (rows on one tick:
// InputError).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "clever/core/error.h"
#include "clever/operator/recorded_timeline.h"
#include "clever/operator/virtual_operator.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".csv");
  std::optional<clever::op::RecordedTimeline> timeline;
  try {
    timeline.emplace(clever::op::ReadRecordedTimeline(path));
  } catch (const clever::InputError&) {
    return 0;
  }
  // What reads, formats: its own text parses again (no InputError here) to the same doubles.
  const clever::op::RecordedTimeline back = clever::op::ParseRecordedTimeline(
      clever::op::FormatRecordedTimeline(timeline->rows, "fuzz"), path);
  if (back.rows.size() != timeline->rows.size()) __builtin_trap();
  for (std::size_t i = 0; i < back.rows.size(); ++i) {
    const clever::op::RecordedRow& a = timeline->rows[i];
    const clever::op::RecordedRow& b = back.rows[i];
    if (!(a.t_s == b.t_s && a.wrench_W.force_N == b.wrench_W.force_N &&
          a.wrench_W.torque_Nm == b.wrench_W.torque_Nm)) {
      __builtin_trap();
    }
  }
  // Played as a scenario plays it: one recorded segment, world frame, from 0 s for 6 s.
  clever::op::VirtualOperator::Params params;
  clever::op::Segment segment;
  segment.duration_s = 6.0;
  segment.shape = clever::op::RecordedShape{*timeline};
  params.timeline.segments.push_back(segment);
  try {
    const clever::op::VirtualOperator hand(params, 1);
    (void)hand.end_tick();
  } catch (const clever::InputError&) {
  }
  return 0;
}
