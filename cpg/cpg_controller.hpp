#pragma once

#include <optional>
#include <string>

#include "core/eval/evaluation.hpp"
#include "cpg/feedback.hpp"
#include "cpg/gait.hpp"
#include "cpg/limit_cycle.hpp"
#include "cpg/matsuoka.hpp"

namespace evocpg::cpg {

// Everything about a CPG that does not change while it runs: the network, its measured
// free-running limit cycle (which fixes A_{1,2} for eqs 13-16) and the gait built on it.
struct CpgModel {
  MatsuokaParams matsuoka;
  CpgNetwork network;
  LimitCycle limit_cycle;
  GaitModel gait;
};

struct CpgModelResult {
  std::optional<CpgModel> model;
  // no_oscillation when the network has no limit cycle, invalid when the gait parameters
  // do not fit it (u_z >= A_{1,2}); reason says which.
  EvalStatus status = EvalStatus::ok;
  std::string reason;
};

CpgModelResult make_cpg_model(const MatsuokaParams& matsuoka, const GaitParams& gait,
                              const LimitCycleSettings& settings = {});

// Network state and gait latches of one running CPG, started from Table II. Each step
// integrates eqs 1-3 over dt with the given feeds held, then evaluates the gait.
class CpgController {
 public:
  explicit CpgController(const CpgModel& model);

  const GaitPose& step(const CpgFeeds& feeds, double dt);
  // Pose for the current network state: at construction, the t = 0 pose of Table II.
  const GaitPose& pose() const { return gait_.pose(); }
  CpgVector outputs() const { return cpg::outputs(state_); }
  const CpgState& network_state() const { return state_; }
  const GaitLatches& gait_latches() const { return gait_.latches(); }
  double time() const { return time_; }
  const CpgModel& model() const { return model_; }

 private:
  CpgModel model_;
  CpgState state_;
  GaitGenerator gait_;
  double time_ = 0.0;
};

}  // namespace evocpg::cpg
