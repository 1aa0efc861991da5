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

WalkResult walk(const std::shared_ptr<const RobotModel>& model, const cpg::CpgModel& cpg_model,
                const WalkSettings& s, const Cancellation& cancellation) {
  const auto wall_start = std::chrono::steady_clock::now();
  WalkResult result;
  Evaluation& e = result.evaluation;

  const double physics_dt = s.world.solver.time_step;
  const long physics_per_control = std::lround(s.control_period / physics_dt);
  if (physics_per_control < 1 || std::fabs(static_cast<double>(physics_per_control) * physics_dt -
                                           s.control_period) > 1e-9 * s.control_period) {
    e = {failed_walk_fitness(s),
         EvalStatus::invalid,
         "the control period (cpg.dt) must be a whole number of physics steps (sim.dt)",
         {}};
    return result;
  }

  const ShoulderJoints arms = shoulder_joints(*model);
  WorldSettings world_settings = s.world;
  if (s.freeze_upper_body) world_settings.frozen_joints = still_upper_body_joints(*model);

  cpg::CpgController controller(cpg_model);
  const double zc = cpg_model.gait.params.zc;
  std::vector<double> targets = walking_ready_pose(*model, zc);
  long ik_clamped =
      set_gait_targets(*model, arms, scaled_pose(controller.pose(), zc, ramp_share(0.0, s.ramp)),
                       targets)
          ? 1
          : 0;
  InitialState initial;
  initial.joint_positions = targets;
  const std::unique_ptr<World> built = make_world(model, world_settings, initial);
  World& world = *built;
  world.set_joint_targets(targets);

  const double weight = s.mass * cpg::kGravity;
  const long settle_steps = std::lround(s.settle / s.control_period);
  const long walk_steps = std::lround(s.duration / s.control_period);
  const long sample_every = std::max(1L, std::lround(s.sample_period / s.control_period));

  double physics_wall_s = 0.0;
  double f_p = 0.0, f_r = 0.0;
  long samples = 0;
  long both_loaded_steps = 0;
  double commanded = 0.0;
  bool fell = false;
  std::optional<std::string> diverged;
  double time_walked = 0.0;
  BaseState start_state;
  BaseState state = world.base_state();
  FsrSensor fsr(s.fsr_error);
  // Targets computed but not yet received by the servos, oldest first.
  std::deque<std::vector<double>> late_targets(
      static_cast<std::size_t>(std::max(0, s.control_delay)), targets);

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
    if (k >= 0) {
      cpg::CpgFeeds feeds{};
      if (s.feedback_enabled) {
        const cpg::CpgVector y = controller.outputs();
        feeds = cpg::feedback_feeds(
            cpg::posture_signals(fsr_reading(fsr.read(world.filtered_pad_forces())), s.mass),
            s.gains, y[0] - y[1]);
      }
      const double t = static_cast<double>(k) * s.control_period;
      const cpg::GaitPose before = scaled_pose(controller.pose(), zc, ramp_share(t, s.ramp));
      const cpg::GaitPose pose = scaled_pose(controller.step(feeds, s.control_period), zc,
                                             ramp_share(t + s.control_period, s.ramp));
      commanded += commanded_advance(before, pose);
      if (set_gait_targets(*model, arms, pose, targets)) ++ik_clamped;
      if (late_targets.empty()) {
        world.set_joint_targets(targets);
      } else {
        late_targets.push_back(targets);
        world.set_joint_targets(late_targets.front());
        late_targets.pop_front();
      }
    }
    const auto physics_start = std::chrono::steady_clock::now();
    const double t_control = static_cast<double>(k) * s.control_period;
    const Eigen::Vector3d force = push_force(s.pushes, t_control, start_state.yaw);
    const bool pushed = force != Eigen::Vector3d::Zero();
    for (long i = 0; i < physics_per_control && !diverged; ++i) {
      if (pushed) world.push_base(force);
      world.step();
      diverged = world.divergence();
    }
    physics_wall_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - physics_start).count();
    if (diverged) break;
    state = world.base_state();
    if (k == -1 || (k == 0 && settle_steps == 0)) start_state = state;

    const PadForces& pads = world.filtered_pad_forces();
    std::array<bool, 2> loaded{};
    for (std::size_t side = 0; side < 2; ++side) {
      double total = 0.0;
      for (double f : pads[side]) total += f;
      loaded[side] = total > s.ds_load_threshold * weight;
    }
    if (s.record_trace) {
      const cpg::CpgVector y = controller.outputs();
      WalkSample sample;
      sample.t = static_cast<double>(k + 1) * s.control_period;
      for (int i = 0; i < cpg::kCpgNeurons; ++i) sample.y[static_cast<std::size_t>(i)] = y[i];
      sample.pose = controller.pose();
      sample.pitch = state.pitch;
      sample.roll = state.roll;
      sample.pelvis = state.position;
      sample.pads = pads;
      sample.loaded = loaded;
      sample.link_origins.reserve(static_cast<std::size_t>(model->link_count()));
      for (int link = 0; link < model->link_count(); ++link) {
        sample.link_origins.push_back(world.link_pose(link).translation());
      }
      result.trace.push_back(std::move(sample));
    }
    if (k < 0) continue;

    time_walked = static_cast<double>(k + 1) * s.control_period;
    if ((k + 1) % sample_every == 0) {
      f_p += std::fabs(state.pitch);
      f_r += std::fabs(state.roll);
      ++samples;
    }
    if (loaded[0] && loaded[1]) ++both_loaded_steps;
    if (state.position.z() < s.fall_height || std::fabs(state.pitch) > s.fall_tilt ||
        std::fabs(state.roll) > s.fall_tilt) {
      fell = true;
      break;
    }
  }

  const double walked_steps = time_walked / s.control_period;
  const Eigen::Vector3d moved = state.position - start_state.position;
  const double heading = start_state.yaw;
  const double forward = std::cos(heading) * moved.x() + std::sin(heading) * moved.y();
  const double lateral = -std::sin(heading) * moved.x() + std::cos(heading) * moved.y();
  e.metrics = {
      {"fell", fell ? 1.0 : 0.0},
      {"time_walked", time_walked},
      {"sim_time", time_walked},
      {"distance_forward", forward},
      {"distance_lateral", lateral},
      {"distance_commanded", commanded},
      {"distance_ratio", commanded != 0.0 ? forward / commanded : 0.0},
      {"heading_drift", wrap_angle(state.yaw - start_state.yaw) * kDegrees},
      {"ds_fraction",
       walked_steps > 0 ? static_cast<double>(both_loaded_steps) / walked_steps : 0.0},
      {"f_p", f_p},
      {"f_r", f_r},
      {"pitch_abs_mean", samples > 0 ? f_p / static_cast<double>(samples) * kDegrees : 0.0},
      {"roll_abs_mean", samples > 0 ? f_r / static_cast<double>(samples) * kDegrees : 0.0},
      {"ik_clamped", static_cast<double>(ik_clamped)},
  };
  if (diverged) {
    e.fitness = failed_walk_fitness(s);
    e.status = EvalStatus::physics_diverged;
    e.reason = *diverged;
  } else {
    const double penalty =
        fell ? s.fall_penalty * (2.0 - time_walked / std::max(s.duration, 1e-12)) : 0.0;
    e.fitness = s.kp * f_p + s.kr * f_r + penalty;  // eq 24
    if (fell) e.reason = "fell after " + std::to_string(time_walked) + " s";
  }
  // The only metrics that are not a function of the inputs: how long this machine took, in
  // all and inside the physics engine (the rest is CPG, IK, FSR feedback and bookkeeping).
  e.metrics["wall_time"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  e.metrics["wall_time_physics"] = physics_wall_s;
  return result;
}

}  // namespace evocpg::sim
