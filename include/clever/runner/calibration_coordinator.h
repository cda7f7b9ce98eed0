#pragma once
/// Payload calibration in a run, as one skill: the calibration skill at the start
/// (`calibration.source: skill`), the mass-only recalibrations of `recalibrate` events, and the
/// on-line estimator (`calibration.online`). It owns their state and reports their metrics
/// (`calibration_*`, `recalibration_*`, `online_payload_*`; scenarios/README.md).
#include <cstdint>
#include <optional>
#include <vector>

#include "clever/calibration/online_payload_estimator.h"
#include "clever/runner/control_mode.h"
#include "clever/runner/skill.h"
#include "clever/sim/clever_sim.h"
#include "clever/skills/calibration_skill.h"

namespace clever::runner {

class CalibrationCoordinator final : public Skill {
 public:
  /// The `mode` column while the calibration skill has the arm.
  static constexpr Mode kMode = static_cast<Mode>(3);

  /// `sim` is read for the truth metrics only (where the payload body is, the MJCF's mass
  /// properties), never for the skill's decisions. Configuration errors throw clever::InputError
  /// naming the scenario's calibration keys.
  CalibrationCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim,
                         const sim::ArmVector& q_init);

  [[nodiscard]] const char* name() const override { return "calibration"; }
  void OnEvent(std::int64_t tick, const scenario::Event& event) override;
  SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host, PeriodClaim& claim) override;
  SkillStatus EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                        ControlOutput& out) override;
  /// While the skill has a job (samples to average) or the on-line estimator exists.
  [[nodiscard]] bool WantsPhysicsTicks() const override {
    return SkillActive() || online_.has_value();
  }
  void OnPhysicsTick(const PhysicsSample& sample) override;
  void AddMetrics(std::map<std::string, double>& metrics) override;

 private:
  // One calibration's outcome and its truth, for the summary metrics.
  struct Record {
    bool ran = false;
    skills::CalibrationReport report;
    sim::DistalMassTruth truth;
    bool payload_carried = false;
  };
  [[nodiscard]] bool SkillActive() const { return skill_ && skill_->active(); }
  void CopyDoneTick(const skills::CalibrationReport& rep);
  [[nodiscard]] Eigen::Vector3d PayloadInSensorFrame() const;
  void AddRecordMetrics(const std::string& prefix, const Record& r,
                        std::map<std::string, double>& m) const;

  const scenario::Scenario& s_;
  const sim::CleverSim& sim_;
  sim::ArmVector q_init_;
  double dt_s_ = 0.0;
  bool has_recalibrate_ = false;
  int payload_body_ = -1;
  std::optional<skills::CalibrationSkill> skill_;
  calibration::OnlinePayloadEstimator::Params online_params_;
  std::optional<calibration::OnlinePayloadEstimator> online_;
  std::int64_t wdot_ticks_ = 1;  ///< the angular acceleration is a difference over this many ticks
  std::vector<Eigen::Vector3d> w_history_;
  long online_too_fast_samples_ = 0;  ///< samples refused: motion too fast for a static model
  double online_mass_set_kg_ = -1.0;  ///< the estimate last handed to the controllers (-1: none)
  long online_contact_samples_ = 0;   ///< samples refused: an unscripted contact was detected
  Record full_, re_;
  long recalibrations_ = 0;
  bool recalibrate_pending_ = false;
  bool outcome_handled_ = true;
  Eigen::Vector3d payload_in_S_at_start_ = Eigen::Vector3d::Zero();
  bool had_arm_ = false;  ///< the control period just ended was under the skill
};

}  // namespace clever::runner
