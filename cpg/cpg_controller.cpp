#include "cpg/cpg_controller.hpp"

namespace evocpg::cpg {

CpgModelResult make_cpg_model(const MatsuokaParams& matsuoka, const GaitParams& gait,
                              const LimitCycleSettings& settings) {
  CpgModelResult result;
  const LimitCycle cycle = measure_limit_cycle(matsuoka, settings);
  if (!cycle.oscillating) {
    result.status = EvalStatus::no_oscillation;
    result.reason = cycle.reason;
    return result;
  }
  GaitModelResult gait_model = make_gait_model(gait, cycle.amplitude_12);
  if (!gait_model.model) {
    result.status = EvalStatus::invalid;
    result.reason = gait_model.invalid_reason;
    return result;
  }
  result.model = CpgModel{.matsuoka = matsuoka,
                          .network = make_cpg_network(matsuoka),
                          .limit_cycle = cycle,
                          .gait = *gait_model.model};
  return result;
}

CpgController::CpgController(const CpgModel& model)
    : model_(model), state_(table_ii_initial_state()), gait_(model_.gait, cpg::outputs(state_)) {}

const GaitPose& CpgController::step(const CpgFeeds& feeds, double dt) {
  const CpgVector feed = Eigen::Map<const CpgVector>(feeds.data());
  state_ = rk4_step(model_.network, state_, feed, dt);
  time_ += dt;
  gait_.step(cpg::outputs(state_));
  return gait_.pose();
}

}  // namespace evocpg::cpg
