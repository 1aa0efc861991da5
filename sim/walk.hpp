#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/eval/cancellation.hpp"
#include "core/eval/evaluation.hpp"
#include "cpg/cpg_controller.hpp"
#include "cpg/feedback.hpp"
#include "sim/robot_model.hpp"
#include "sim/world.hpp"

namespace evocpg::sim {

// A shove of the pelvis during the walk, for robustness trials and disturbance scenarios.
struct Push {
  double time = 0.0;      // s after the CPG starts
  double impulse = 0.0;   // N s
  double duration = 0.1;  // s over which the impulse is spread (a constant force)
  // Unit vector in the horizontal plane of the robot's start heading (x forward, y to its
  // left): (0, 1) pushes it to its left.
  Eigen::Vector2d direction = Eigen::Vector2d::UnitY();
};

// What the controller's FSR readings get wrong: a bias per pad, and white noise added at
// every control period (drawn from `seed`), on top of the low-pass of WorldSettings. The
// walk's own measurements (double support, the trace) read the true filtered forces.
struct FsrError {
  double noise = 0.0;  // N: standard deviation per pad and control period
  PadForces bias{};    // N, indexed [Side][Pad]
  std::uint64_t seed = 0;
};

// How a walk is run and scored (eq 24). Everything about the robot is in the RobotModel and
// everything about the CPG in the CpgModel; this is the experiment around them.
struct WalkSettings {
  WorldSettings world;
  double duration = 30.0;  // s of walking, after the settle
  // s holding the CPG's t = 0 pose before the CPG starts, so the robot stands on both feet
  // when the first swing begins.
  double settle = 0.5;
  // s over which the gait's excursions (P_x, P_y, P_z - Z_c, theta) grow smoothly from 0 to
  // their full size. The CPG itself starts at full amplitude from Table II, whose y1 - y2 = 0
  // is a zero crossing at full speed: unramped, the pelvis is kicked sideways at the first
  // instant. 0 applies the gait as generated.
  double ramp = 0.0;
  // The CPG, the gait, the leg IK and the feedback run once per control period, a whole
  // number of physics steps (cpg.dt is the control period).
  double control_period = 1e-3;  // s
  bool feedback_enabled = false;
  cpg::FeedbackGains gains;
  double mass = 5.5;  // kg, m of S_v in eqs 17-22
  // Shoulder-pitch joints follow eqs 9-10; the other upper-body joints hold zero and, when
  // frozen, are built rigid (they cost solver rows and do nothing in the paper's gait).
  bool freeze_upper_body = true;

  double sample_period = 0.01;  // s: eq 24 sums |pitch| and |roll| sampled at 100 Hz
  // A foot is loaded when its filtered FSR total exceeds this share of m g; double support
  // is both feet loaded.
  double ds_load_threshold = 0.1;
  double fall_height = 0.16;  // m: pelvis centre below this is a fall (standing: 0.2695)
  double fall_tilt = 0.7853981633974483;  // rad: pelvis pitch or roll beyond 45 degrees
  double kp = 5.0;                        // eq 24 weights (paper: k_p = 5, k_r = 1)
  double kr = 1.0;
  // P of eq 24 for a fall: fall_penalty * (2 - time_walked / duration), so any fall costs
  // more than the fall_penalty and a later fall less than an earlier one.
  double fall_penalty = 1000.0;
  std::vector<Push> pushes;  // may overlap: their forces add
  // Control periods between computing the joint targets and the servos receiving them: a
  // controller that is late, as a bus or a slow loop makes it.
  int control_delay = 0;
  FsrError fsr_error;
  bool record_trace = false;
};

// The fitness of a walk that could not be scored (a diverged or unbuildable one): that of
// a fall at the first instant, so no walk that was scored is worse.
double failed_walk_fitness(const WalkSettings& settings);

// One row of a walk's time series (every control period).
struct WalkSample {
  double t = 0.0;  // s since the CPG started (negative during the settle)
  std::array<double, cpg::kCpgNeurons> y{};
  cpg::GaitPose pose;
  double pitch = 0.0;                                // rad
  double roll = 0.0;                                 // rad
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();  // m, world
  PadForces pads{};                                  // N, filtered as an FSR reports them
  std::array<bool, 2> loaded{};                      // [Side]: foot carries load
  // m, world: the origin of every link frame, indexed as RobotModel::links(), for drawing
  // the robot.
  std::vector<Eigen::Vector3d> link_origins;
};

struct WalkResult {
  Evaluation evaluation;
  std::vector<WalkSample> trace;  // empty unless settings.record_trace
};

// The upper-body joints the gait never moves, which freeze_upper_body builds rigid: all but
// the shoulder pitches.
std::vector<int> still_upper_body_joints(const RobotModel& model);

// Rolls the CPG out on the robot: eqs 1-16 -> leg IK -> joint servos, FSR -> eqs 17-22 ->
// eq 1 when feedback is enabled, and scores the walk with eq 24. A pure function of its
// arguments; physics blow-ups and falls are statuses of the result, never exceptions. Once
// `cancellation` is cancelled the walk stops within one control period and returns status
// `cancelled` (no metrics, no trace).
WalkResult walk(const std::shared_ptr<const RobotModel>& model, const cpg::CpgModel& cpg,
                const WalkSettings& settings,
                const Cancellation& cancellation = Cancellation::never());

}  // namespace evocpg::sim
