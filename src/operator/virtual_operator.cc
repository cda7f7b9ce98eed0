#include "clever/operator/virtual_operator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "check.h"
#include "clever/core/ticks.h"

namespace clever::op {
namespace {
using internal::Num;

std::string SegmentKey(std::size_t i) { return "timeline.segments[" + std::to_string(i) + "]"; }

Wrench Rotated(const Eigen::Matrix3d& R, const Wrench& w) {
  Wrench out;
  out.force_N = R * w.force_N;
  out.torque_Nm = R * w.torque_Nm;
  return out;
}

Wrench Scaled(const Wrench& w, double s) {
  Wrench out;
  out.force_N = s * w.force_N;
  out.torque_Nm = s * w.torque_Nm;
  return out;
}

Wrench Plus(const Wrench& a, const Wrench& b) {
  Wrench out;
  out.force_N = a.force_N + b.force_N;
  out.torque_Nm = a.torque_Nm + b.torque_Nm;
  return out;
}

// Envelope of one zigzag symbol at local tick j of its period: half-cosine rise, hold, half-cosine
// fall, pause.
double ZigzagEnvelope(std::int64_t j, std::int64_t rise, std::int64_t hold) {
  if (j < rise)
    return 0.5 * (1.0 - std::cos(kPi * static_cast<double>(j) / static_cast<double>(rise)));
  if (j < rise + hold) return 1.0;
  if (j < 2 * rise + hold) {
    return 0.5 *
           (1.0 + std::cos(kPi * static_cast<double>(j - rise - hold) / static_cast<double>(rise)));
  }
  return 0.0;
}

Eigen::Matrix3d FrameRotation_W(Frame frame, const Observation& obs) {
  switch (frame) {
    case Frame::kPlatform:
      return PlatformTransform(obs.platform_W).R;
    case Frame::kTool:
      return obs.X_W_tcp.R;
    case Frame::kWorld:
      break;
  }
  return Eigen::Matrix3d::Identity();
}
}  // namespace

void VirtualOperator::Params::Validate() const {
  internal::RequirePositive(dt_s, "dt_s");
  timeline.Validate();
  tremor.Validate(dt_s);
  for (std::size_t i = 0; i < timeline.segments.size(); ++i) {
    const Segment& s = timeline.segments[i];
    const std::string key = SegmentKey(i);
    const std::int64_t n = ToTicks(s.start_s + s.duration_s, dt_s) - ToTicks(s.start_s, dt_s);
    if (n < 1) {
      throw InputError(
          "", 0, key + ".duration_s",
          "must cover at least one tick of " + Num(dt_s) + " s, got " + Num(s.duration_s));
    }
    if (const auto* sine = std::get_if<SineShape>(&s.shape)) {
      if (!(sine->frequency_hz < 0.5 / dt_s)) {
        throw InputError("", 0, key + ".sine.frequency_hz",
                         "must be below half the tick rate (" + Num(0.5 / dt_s) + " Hz), got " +
                             Num(sine->frequency_hz));
      }
    }
    if (const auto* zz = std::get_if<ZigzagShape>(&s.shape)) {
      const std::int64_t period = 2 * ToTicks(zz->rise_s, dt_s) +
                                  ToTicks(zz->symbol_duration_s, dt_s) + ToTicks(zz->pause_s, dt_s);
      const std::int64_t pattern =
          zz->repetitions * static_cast<std::int64_t>(zz->symbols.size()) * period;
      if (ToTicks(zz->symbol_duration_s, dt_s) < 1) {
        throw InputError("", 0, key + ".zigzag.symbol_duration_s",
                         "must cover at least one tick of " + Num(dt_s) + " s, got " +
                             Num(zz->symbol_duration_s));
      }
      if (pattern > n) {
        throw InputError(
            "", 0, key + ".duration_s",
            "is shorter than its zigzag pattern (" + Num(zz->PatternDuration_s()) +
                " s = repetitions * symbols * (2 rise_s + symbol_duration_s + pause_s)), got " +
                Num(s.duration_s));
      }
    }
  }
}

namespace {
std::int64_t MaxDelayTicks(const VirtualOperator::Params& p) {
  p.Validate();  // before anything is built from the parameters
  std::int64_t d = 0;
  for (const Segment& s : p.timeline.segments) {
    if (const auto* lead = std::get_if<LeadShape>(&s.shape))
      d = std::max(d, ToTicks(lead->reaction_delay_s, p.dt_s));
    if (const auto* sw = std::get_if<SidewaysShape>(&s.shape))
      d = std::max(d, ToTicks(sw->hand.reaction_delay_s, p.dt_s));
  }
  return d;
}
}  // namespace

VirtualOperator::VirtualOperator(const Params& params, std::uint64_t seed)
    : params_(params),
      seen_(MaxDelayTicks(params)),
      tremor_(params.tremor, params.dt_s, Rng(seed, "tremor")) {
  const double dt = params_.dt_s;
  for (const Segment& s : params_.timeline.segments) {
    Compiled c;
    c.start_tick = ToTicks(s.start_s, dt);
    c.end_tick = ToTicks(s.start_s + s.duration_s, dt);
    if (const auto* zz = std::get_if<ZigzagShape>(&s.shape)) {
      c.rise_ticks = ToTicks(zz->rise_s, dt);
      c.hold_ticks = ToTicks(zz->symbol_duration_s, dt);
      c.pause_ticks = ToTicks(zz->pause_s, dt);
      c.pattern_ticks = zz->repetitions * static_cast<std::int64_t>(zz->symbols.size()) *
                        (2 * c.rise_ticks + c.hold_ticks + c.pause_ticks);
    }
    if (const auto* lead = std::get_if<LeadShape>(&s.shape)) {
      c.delay_ticks = ToTicks(lead->reaction_delay_s, dt);
      c.lead.emplace(*lead);
    }
    if (const auto* sw = std::get_if<SidewaysShape>(&s.shape)) {
      c.delay_ticks = ToTicks(sw->hand.reaction_delay_s, dt);
      c.sideways.emplace(*sw, dt);
    }
    if (const auto* rec = std::get_if<RecordedShape>(&s.shape)) {
      c.recorded = true;
      for (const RecordedRow& r : rec->timeline.rows) {
        const std::int64_t t = c.start_tick + ToTicks(r.t_s, dt);
        if (!c.row_ticks.empty() && t <= c.row_ticks.back()) {
          throw InputError(rec->timeline.file, r.line, "",
                           "column 1: time " + Num(r.t_s) + " s falls on tick " +
                               std::to_string(t - c.start_tick) +
                               ", as the previous row's (tick period " + Num(dt) + " s)");
        }
        c.row_ticks.push_back(t);
      }
    }
    compiled_.push_back(std::move(c));
  }
  active_.reserve(compiled_.size());
}

Wrench VirtualOperator::Evaluate(std::size_t i, std::int64_t tick, const Observation& obs) {
  const Segment& s = params_.timeline.segments[i];
  Compiled& c = compiled_[i];
  const std::int64_t j = tick - c.start_tick;  // local tick, in [0, end - start)
  Wrench local;
  if (const auto* k = std::get_if<ConstantShape>(&s.shape)) {
    local = k->wrench;
  } else if (const auto* ramp = std::get_if<RampShape>(&s.shape)) {
    const double u = static_cast<double>(j) / static_cast<double>(c.end_tick - c.start_tick);
    local = Plus(Scaled(ramp->from, 1.0 - u), Scaled(ramp->to, u));
  } else if (const auto* sine = std::get_if<SineShape>(&s.shape)) {
    const double t_s = static_cast<double>(j) * params_.dt_s;
    local = Plus(
        sine->offset,
        Scaled(sine->amplitude, std::sin(2.0 * kPi * sine->frequency_hz * t_s + sine->phase_rad)));
  } else if (const auto* zz = std::get_if<ZigzagShape>(&s.shape)) {
    if (j < c.pattern_ticks) {
      const std::int64_t period = 2 * c.rise_ticks + c.hold_ticks + c.pause_ticks;
      const auto symbol =
          static_cast<std::size_t>((j / period) % static_cast<std::int64_t>(zz->symbols.size()));
      local = Scaled(zz->symbols[symbol], ZigzagEnvelope(j % period, c.rise_ticks, c.hold_ticks));
    }
  } else if (const auto* rec = std::get_if<RecordedShape>(&s.shape)) {  // in W
    // The last row at or before this tick (zero-order hold); none yet: zero.
    const auto after = std::upper_bound(c.row_ticks.begin(), c.row_ticks.end(), tick);
    if (after == c.row_ticks.begin()) return Wrench{};
    return rec->timeline.rows[static_cast<std::size_t>(after - c.row_ticks.begin() - 1)].wrench_W;
  } else if (c.lead) {  // lead: already in W
    return c.lead->Step(seen_.Delayed(c.delay_ticks));
  } else {  // sideways worker: already in W
    return c.sideways->Step(seen_.Delayed(c.delay_ticks));
  }
  return s.frame == Frame::kWorld ? local : Rotated(FrameRotation_W(s.frame, obs), local);
}

Wrench VirtualOperator::Step(std::int64_t tick, const Observation& obs) {
  seen_.Push(tick, obs);
  // The tremor's filter runs at every tick while a segment may still come, and no more after the
  // last one's end, where no wrench would carry it (the same wrenches, without the draws; a
  // scenario without segments draws none).
  Wrench tremor_W;
  if (tick < end_tick()) tremor_W = tremor_.Step();
  active_.clear();
  Wrench sum_W;
  bool tremor_applies = false;
  for (std::size_t i = 0; i < compiled_.size(); ++i) {
    if (tick < compiled_[i].start_tick || tick >= compiled_[i].end_tick) continue;
    const Wrench w = Evaluate(i, tick, obs);
    // A recorded hand is on the gripper only where it pushes; it carries its own tremor.
    if (compiled_[i].recorded && w.force_N.isZero(0.0) && w.torque_Nm.isZero(0.0)) continue;
    active_.push_back(i);
    tremor_applies |= !compiled_[i].recorded;
    sum_W = Plus(sum_W, w);
  }
  if (tremor_applies) sum_W = Plus(sum_W, tremor_W);
  last_W_ = sum_W;
  last_P_ = Rotated(PlatformTransform(obs.platform_W).R.transpose(), sum_W);
  replaced_active_ = false;
  return sum_W;
}

void VirtualOperator::ReplaceLast(const Wrench& hand_W, const Observation& obs) {
  last_W_ = hand_W;
  last_P_ = Rotated(PlatformTransform(obs.platform_W).R.transpose(), hand_W);
  replaced_active_ = !hand_W.force_N.isZero(0.0) || !hand_W.torque_Nm.isZero(0.0);
}

bool VirtualOperator::lead_done() const {
  bool any = false;
  for (const Compiled& c : compiled_) {
    if (c.lead) {
      if (!c.lead->done()) return false;
      any = true;
    }
    if (c.sideways) {
      if (!c.sideways->done()) return false;
      any = true;
    }
  }
  return any;
}

bool VirtualOperator::lead_done(std::size_t segment) const {
  const Compiled& c = compiled_.at(segment);
  return c.lead && c.lead->done();
}

std::int64_t VirtualOperator::end_tick() const {
  std::int64_t end = 0;
  for (const Compiled& c : compiled_) end = std::max(end, c.end_tick);
  return end;
}

int VirtualOperator::sideways_phase() const {
  int phase = -1;
  for (const std::size_t i : active_) {
    if (compiled_[i].sideways) phase = compiled_[i].sideways->phase_code();
  }
  return phase;
}

}  // namespace clever::op
