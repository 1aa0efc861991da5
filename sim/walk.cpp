#include "sim/walk.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>

#include "core/eval/random.hpp"
#include "sim/leg_ik.hpp"

namespace evocpg::sim {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

struct ShoulderJoints {
  int left = -1;
  int right = -1;
};

ShoulderJoints shoulder_joints(const RobotModel& model) {
  return {model.joint_index("l_shoulder_pitch"), model.joint_index("r_shoulder_pitch")};
}

// Joint targets for a gait pose: the ankle positions relative to the pelvis centre
// (eqs 4-8, 13-16: x forward, P_z measured downwards, both ankles shifted by P_y so the
// pelvis sits over the stance foot) through the leg IK with the soles flat; the shoulder
// pitches from eqs 9-10. Returns whether any leg target had to be clamped.
bool set_gait_targets(const RobotModel& model, const ShoulderJoints& arms,
                      const cpg::GaitPose& pose, std::vector<double>& q) {
  bool clamped = false;
  for (const Side side : {Side::left, Side::right}) {
    const LegChain& leg = model.leg(side);
    const bool left = side == Side::left;
    const Eigen::Vector3d ankle(left ? pose.pxl : pose.pxr, leg.hip_in_pelvis.y() + pose.py,
                                -(left ? pose.pzl : pose.pzr));
    const LegIkSolution solution = solve_leg_ik_flat_foot(leg, ankle, 0.0);
    for (std::size_t j = 0; j < solution.angles.size(); ++j) {
      q[static_cast<std::size_t>(leg.joints[j])] = solution.angles[j];
    }
    clamped |= !solution.exact();
  }
  q[static_cast<std::size_t>(arms.left)] = pose.theta_l;
  q[static_cast<std::size_t>(arms.right)] = pose.theta_r;
  return clamped;
}

cpg::FsrReading fsr_reading(const PadForces& pads) {
  auto foot = [&](Side side) {
    const auto& p = pads[static_cast<std::size_t>(side)];
    return cpg::FootPads{
        p[static_cast<std::size_t>(Pad::front_left)], p[static_cast<std::size_t>(Pad::front_right)],
        p[static_cast<std::size_t>(Pad::back_left)], p[static_cast<std::size_t>(Pad::back_right)]};
  };
  return {foot(Side::left), foot(Side::right)};
}

// The gait pose with its excursions scaled by `share` (0: standing at Z_c, 1: as generated).
cpg::GaitPose scaled_pose(const cpg::GaitPose& pose, double zc, double share) {
  cpg::GaitPose scaled = pose;
  scaled.pxl *= share;
  scaled.pxr *= share;
  scaled.py *= share;
  scaled.pzl = zc + share * (pose.pzl - zc);
  scaled.pzr = zc + share * (pose.pzr - zc);
  scaled.theta_l *= share;
  scaled.theta_r *= share;
  return scaled;
}

// C1-smooth rise from 0 at t = 0 to 1 at t = duration.
double ramp_share(double t, double duration) {
  if (duration <= 0.0 || t >= duration) return 1.0;
  const double x = std::max(0.0, t / duration);
  return x * x * (3.0 - 2.0 * x);
}

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

// The pelvis advance the gait asks for over one control period: the stance ankle (the lower
// one; in double support both move together) moves backwards under the pelvis.
double commanded_advance(const cpg::GaitPose& before, const cpg::GaitPose& after) {
  const bool left_stance = before.pzl >= before.pzr;
  return left_stance ? before.pxl - after.pxl : before.pxr - after.pxr;
}

// The force (N, world frame) of the pushes under way at `t`: each along its direction in the
// start frame turned by the start heading, its impulse spread evenly over its duration.
Eigen::Vector3d push_force(const std::vector<Push>& pushes, double t, double start_yaw) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  const double c = std::cos(start_yaw);
  const double s = std::sin(start_yaw);
  for (const Push& push : pushes) {
    if (push.duration <= 0.0 || t < push.time || t >= push.time + push.duration) continue;
    const Eigen::Vector2d& d = push.direction;
    force += Eigen::Vector3d(c * d.x() - s * d.y(), s * d.x() + c * d.y(), 0.0) *
             (push.impulse / push.duration);
  }
  return force;
}

// The pad forces the controller reads: the filtered ones with the FSR's bias and noise.
class FsrSensor {
 public:
  explicit FsrSensor(const FsrError& error) : error_(error), rng_(error.seed) {}

  const PadForces& read(const PadForces& filtered) {
    if (error_.noise == 0.0 && error_.bias == PadForces{}) return filtered;
    for (std::size_t side = 0; side < 2; ++side) {
      for (std::size_t pad = 0; pad < kPadCount; ++pad) {
        const double noise = error_.noise == 0.0 ? 0.0 : error_.noise * rng_.normal();
        reading_[side][pad] = filtered[side][pad] + error_.bias[side][pad] + noise;
      }
    }
    return reading_;
  }

 private:
  FsrError error_;
  Rng rng_;
  PadForces reading_{};
};

}  // namespace

double failed_walk_fitness(const WalkSettings& settings) {
  return 2.0 * settings.fall_penalty;  // eq 24's P for a fall at t = 0
}

std::vector<int> still_upper_body_joints(const RobotModel& model) {
  const ShoulderJoints arms = shoulder_joints(model);
  std::vector<int> still;
  for (int j = 0; j < model.joint_count(); ++j) {
    const Joint& joint = model.joint(j);
    if (joint.movable() && joint.group == JointGroup::upper_body && j != arms.left &&
        j != arms.right) {
      still.push_back(j);
    }
  }
  return still;
}

namespace {

// The physics steps of one control period, or nothing if the period is not a whole number of
// them.
std::optional<long> physics_steps_per_control(const WalkSettings& s) {
  const double physics_dt = s.world.time_step;
  const long steps = std::lround(s.control_period / physics_dt);
  if (steps < 1 || std::fabs(static_cast<double>(steps) * physics_dt - s.control_period) >
                       1e-9 * s.control_period) {
    return std::nullopt;
  }
  return steps;
}

// What one walk changes as it goes, beside the robot model and the settings it only reads (as
// MuJoCo keeps mjData beside mjModel).
struct WalkState {
  WalkState(const std::shared_ptr<const RobotModel>& model, const cpg::CpgModel& cpg_model,
            const WalkSettings& s)
      : arms(shoulder_joints(*model)),
        controller(cpg_model),
        zc(cpg_model.gait.params.zc),
        fsr(s.fsr_error) {
    WorldSettings world_settings = s.world;
    if (s.freeze_upper_body) world_settings.frozen_joints = still_upper_body_joints(*model);
    targets = walking_ready_pose(*model, zc);
    const cpg::GaitPose first = scaled_pose(controller.pose(), zc, ramp_share(0.0, s.ramp));
    if (set_gait_targets(*model, arms, first, targets)) ik_clamped = 1;
    InitialState initial;
    initial.joint_positions = targets;
    world = make_world(model, world_settings, initial);
    world->set_joint_targets(targets);
    state = world->base_state();
    late_targets.assign(static_cast<std::size_t>(std::max(0, s.control_delay)), targets);
  }

  ShoulderJoints arms;
  cpg::CpgController controller;
  double zc;
  std::vector<double> targets;
  long ik_clamped = 0;
  std::unique_ptr<World> world;
  FsrSensor fsr;
  // Targets computed but not yet received by the servos, oldest first.
  std::deque<std::vector<double>> late_targets;
  BaseState start_state;
  BaseState state;
  // What the score and the metrics sum.
  double physics_wall_s = 0.0;
  double f_p = 0.0, f_r = 0.0;
  long samples = 0;
  long both_loaded_steps = 0;
  double commanded = 0.0;
  bool fell = false;
  std::optional<std::string> diverged;
  double time_walked = 0.0;
};

// Control period k: the CPG's step (eqs 1-3, with the FSR feedback of eqs 17-22) and its
// pose as joint targets (eqs 4-10, 13-16), which the servos receive control_delay periods
// later.
void control(WalkState& w, const RobotModel& model, const WalkSettings& s, long k) {
  cpg::CpgFeeds feeds{};
  if (s.feedback_enabled) {
    const cpg::CpgVector y = w.controller.outputs();
    feeds = cpg::feedback_feeds(
        cpg::posture_signals(fsr_reading(w.fsr.read(w.world->filtered_pad_forces())), s.mass),
        s.gains, y[0] - y[1]);
  }
  const double t = static_cast<double>(k) * s.control_period;
  const cpg::GaitPose before = scaled_pose(w.controller.pose(), w.zc, ramp_share(t, s.ramp));
  const cpg::GaitPose pose = scaled_pose(w.controller.step(feeds, s.control_period), w.zc,
                                         ramp_share(t + s.control_period, s.ramp));
  w.commanded += commanded_advance(before, pose);
  if (set_gait_targets(model, w.arms, pose, w.targets)) ++w.ik_clamped;
  if (w.late_targets.empty()) {
    w.world->set_joint_targets(w.targets);
  } else {
    w.late_targets.push_back(w.targets);
    w.world->set_joint_targets(w.late_targets.front());
    w.late_targets.pop_front();
  }
}

// The physics steps of control period k, under the pushes of its start, each step checked for
// divergence. False once the engine diverged.
bool step_physics(WalkState& w, const WalkSettings& s, long k, long physics_per_control) {
  const auto physics_start = std::chrono::steady_clock::now();
  const double t_control = static_cast<double>(k) * s.control_period;
  const Eigen::Vector3d force = push_force(s.pushes, t_control, w.start_state.yaw);
  const bool pushed = force != Eigen::Vector3d::Zero();
  for (long i = 0; i < physics_per_control && !w.diverged; ++i) {
    if (pushed) w.world->push_base(force);
    w.world->step();
    w.diverged = w.world->divergence();
  }
  w.physics_wall_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - physics_start).count();
  return !w.diverged;
}

// Which feet carry more than ds_load_threshold of the robot's weight: both in double support.
std::array<bool, 2> foot_load(const PadForces& pads, const WalkSettings& s) {
  const double weight = s.mass * cpg::kGravity;
  std::array<bool, 2> loaded{};
  for (std::size_t side = 0; side < 2; ++side) {
    double total = 0.0;
    for (double f : pads[side]) total += f;
    loaded[side] = total > s.ds_load_threshold * weight;
  }
  return loaded;
}

// The trace's sample at the end of control period k.
WalkSample record(const WalkState& w, const RobotModel& model, const WalkSettings& s,
                  const PadForces& pads, const std::array<bool, 2>& loaded, long k) {
  const cpg::CpgVector y = w.controller.outputs();
  WalkSample sample;
  sample.t = static_cast<double>(k + 1) * s.control_period;
  for (int i = 0; i < cpg::kCpgNeurons; ++i) sample.y[static_cast<std::size_t>(i)] = y[i];
  sample.pose = w.controller.pose();
  sample.pitch = w.state.pitch;
  sample.roll = w.state.roll;
  sample.pelvis = w.state.position;
  sample.pads = pads;
  sample.loaded = loaded;
  sample.link_origins.reserve(static_cast<std::size_t>(model.link_count()));
  for (int link = 0; link < model.link_count(); ++link) {
    sample.link_origins.push_back(w.world->link_pose(link).translation());
  }
  return sample;
}

// Control period k of the walk proper: eq 24's sums of |pitch| and |roll| at the sample period,
// the double-support count, and the fall check. False once the robot fell.
bool score(WalkState& w, const WalkSettings& s, const std::array<bool, 2>& loaded, long k,
           long sample_every) {
  w.time_walked = static_cast<double>(k + 1) * s.control_period;
  if ((k + 1) % sample_every == 0) {
    w.f_p += std::fabs(w.state.pitch);
    w.f_r += std::fabs(w.state.roll);
    ++w.samples;
  }
  if (loaded[0] && loaded[1]) ++w.both_loaded_steps;
  w.fell = w.state.position.z() < s.fall_height || std::fabs(w.state.pitch) > s.fall_tilt ||
           std::fabs(w.state.roll) > s.fall_tilt;
  return !w.fell;
}

// The walk's fitness (eq 24 with its fall penalty) and its metrics.
void finish(const WalkState& w, const WalkSettings& s, Evaluation& e) {
  const double walked_steps = w.time_walked / s.control_period;
  const Eigen::Vector3d moved = w.state.position - w.start_state.position;
  const double heading = w.start_state.yaw;
  const double forward = std::cos(heading) * moved.x() + std::sin(heading) * moved.y();
  const double lateral = -std::sin(heading) * moved.x() + std::cos(heading) * moved.y();
  const double samples = static_cast<double>(w.samples);
  e.metrics = {
      {"fell", w.fell ? 1.0 : 0.0},
      {"time_walked", w.time_walked},
      {"sim_time", w.time_walked},
      {"distance_forward", forward},
      {"distance_lateral", lateral},
      {"distance_commanded", w.commanded},
      {"distance_ratio", w.commanded != 0.0 ? forward / w.commanded : 0.0},
      {"heading_drift", wrap_angle(w.state.yaw - w.start_state.yaw) * kDegrees},
      {"ds_fraction",
       walked_steps > 0 ? static_cast<double>(w.both_loaded_steps) / walked_steps : 0.0},
      {"f_p", w.f_p},
      {"f_r", w.f_r},
      {"pitch_abs_mean", w.samples > 0 ? w.f_p / samples * kDegrees : 0.0},
      {"roll_abs_mean", w.samples > 0 ? w.f_r / samples * kDegrees : 0.0},
      {"ik_clamped", static_cast<double>(w.ik_clamped)},
  };
  if (w.diverged) {
    e.fitness = failed_walk_fitness(s);
    e.status = EvalStatus::physics_diverged;
    e.reason = *w.diverged;
  } else {
    const double penalty =
        w.fell ? s.fall_penalty * (2.0 - w.time_walked / std::max(s.duration, 1e-12)) : 0.0;
    e.fitness = s.kp * w.f_p + s.kr * w.f_r + penalty;  // eq 24
    if (w.fell) e.reason = "fell after " + std::to_string(w.time_walked) + " s";
  }
}

}  // namespace

// The settle (k < 0: the robot stands in the CPG's first pose) and the walk, one control period
// at a time: control, physics, foot load, the trace, the score.
WalkResult walk(const std::shared_ptr<const RobotModel>& model, const cpg::CpgModel& cpg_model,
                const WalkSettings& s, const Cancellation& cancellation) {
  const auto wall_start = std::chrono::steady_clock::now();
  WalkResult result;
  Evaluation& e = result.evaluation;
  const std::optional<long> physics_per_control = physics_steps_per_control(s);
  if (!physics_per_control) {
    e = {failed_walk_fitness(s),
         EvalStatus::invalid,
         "the control period (cpg.dt) must be a whole number of physics steps (sim.dt)",
         {}};
    return result;
  }
  WalkState w(model, cpg_model, s);
  const long settle_steps = std::lround(s.settle / s.control_period);
  const long walk_steps = std::lround(s.duration / s.control_period);
  const long sample_every = std::max(1L, std::lround(s.sample_period / s.control_period));
  for (long k = -settle_steps; k < walk_steps; ++k) {
    // One relaxed load per control period, beside a control step and its physics steps.
    if (cancellation.cancelled()) {
      result.trace.clear();
      e = {failed_walk_fitness(s),
           EvalStatus::cancelled,
           "cancelled at t = " + std::to_string(static_cast<double>(k) * s.control_period) + " s",
           {}};
      return result;
    }
    if (k >= 0) control(w, *model, s, k);
    if (!step_physics(w, s, k, *physics_per_control)) break;
    w.state = w.world->base_state();
    if (k == -1 || (k == 0 && settle_steps == 0)) w.start_state = w.state;
    const PadForces& pads = w.world->filtered_pad_forces();
    const std::array<bool, 2> loaded = foot_load(pads, s);
    if (s.record_trace) result.trace.push_back(record(w, *model, s, pads, loaded, k));
    if (k >= 0 && !score(w, s, loaded, k, sample_every)) break;
  }
  finish(w, s, e);
  // The only metrics that are not a function of the inputs: how long this machine took, in
  // all and inside the physics engine (the rest is CPG, IK, FSR feedback and bookkeeping).
  e.metrics["wall_time"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  e.metrics["wall_time_physics"] = w.physics_wall_s;
  return result;
}

}  // namespace evocpg::sim
