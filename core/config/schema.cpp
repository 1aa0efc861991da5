#include "core/config/schema.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace evocpg::config {

namespace {

FieldSpec real(std::string path, double def, std::optional<Bound> lo, std::optional<Bound> hi,
               std::string unit, std::string doc) {
  return {std::move(path), Kind::real, def, lo, hi, {}, std::move(unit), std::move(doc)};
}
FieldSpec nullable_real(std::string path, std::optional<Bound> lo, std::optional<Bound> hi,
                        std::string unit, std::string doc) {
  return {std::move(path), Kind::real,    std::monostate{}, lo, hi, {},
          std::move(unit), std::move(doc)};
}
FieldSpec integer(std::string path, std::int64_t def, std::optional<Bound> lo,
                  std::optional<Bound> hi, std::string doc) {
  return {std::move(path), Kind::integer, def, lo, hi, {}, "", std::move(doc)};
}
FieldSpec boolean(std::string path, bool def, std::string doc) {
  return {std::move(path), Kind::boolean, def, {}, {}, {}, "", std::move(doc)};
}
FieldSpec text(std::string path, std::string def, std::string doc) {
  return {std::move(path), Kind::text, std::move(def), {}, {}, {}, "", std::move(doc)};
}
FieldSpec choice(std::string path, std::string def, std::vector<std::string> choices,
                 std::string doc) {
  return {std::move(path),    Kind::choice, std::move(def), {}, {},
          std::move(choices), "",           std::move(doc)};
}

FieldSpec presentation(FieldSpec field) {
  field.affects_results = false;
  return field;
}

constexpr Bound above(double v) {
  return {v, false};
}
constexpr Bound at_least(double v) {
  return {v, true};
}
constexpr Bound at_most(double v) {
  return {v, true};
}
constexpr Bound below(double v) {
  return {v, false};
}

// Bounds of the keys that become counts of steps, samples or items. Each keeps its count
// well inside the integers the code counts in and a run finite; count_limits() bounds the
// counts that several keys make together.
constexpr double kMinStep = 1e-6;          // s or tau: far below every time scale modelled
constexpr double kOneDay = 86400.0;        // s: the longest walk, trace or timeout
constexpr double kMaxF1Time = 1e5;         // tau: 1.7e4 periods of the network at tau = 1
constexpr double kMaxBatch = 1e5;          // candidates of one generation
constexpr double kMaxEvaluations = 1e9;    // evaluations of one run (counted in int)
constexpr double kMaxControlSteps = 1e8;   // a day's walk at the paper's 1 ms control period
constexpr double kMaxPhysicsSteps = 1e9;   // of one walk
constexpr double kMaxStoredSamples = 1e7;  // kept in memory by one evaluation or trace
constexpr double kMaxQbits = 1e7;          // Q-bit angles of one population

std::vector<FieldSpec> all_fields() {
  return {
      presentation(text("description", "", "Free text describing the config.")),
      choice("objective", "f1",
             {"f1", "f2", "dejong1", "dejong2", "dejong3", "dejong4", "knapsack"},
             "What a candidate is evaluated on: eq 23 (f1, no physics), eq 24 (f2, a walk of "
             "HSR-IX in Bullet), De Jong F1-F4, or 0/1 knapsack."),
      integer("seed", 1, at_least(0), {},
              "Run seed: the optimiser's generator and every evaluation's randomness derive "
              "from it."),

      // Matsuoka network, eqs 1-3 and Tables I-II.
      real("cpg.tau", 1.0, above(0), {}, "s", "Time constant tau of eq 1; the paper's A_tau."),
      real("cpg.tau_ratio", 0.5, above(0), at_most(1), "", "tau/tau' (paper: 1/2)."),
      real("cpg.beta", 2.5, above(0), {}, "", "Self-inhibition weight beta of eq 1."),
      real("cpg.u0", 1.7886, above(0), {}, "", "Tonic input u0 of eq 1 (sets the amplitude)."),
      real("cpg.w1", 4.718, {}, {}, "", "Free connecting weight w1 of Table I."),
      real("cpg.w2", -3.907, {}, {}, "", "Free connecting weight w2 of Table I."),
      real("cpg.dt", 0.001, at_least(kMinStep), at_most(0.1), "s", "Fixed RK4 step of eqs 1-2."),

      // Gait generator, eqs 4-10 and 13-16. The paper gives A_x, A_y, A_z in cm.
      real("gait.zc", 0.2395, above(0), {}, "m", "Offset Z_c: pelvis-to-ankle height."),
      real("gait.ax", 0.015, at_least(0), {}, "m", "Sagittal amplitude A_x (eqs 6-7, 15-16)."),
      real("gait.ay", 0.03, at_least(0), {}, "m", "Lateral amplitude A_y (eq 8)."),
      real("gait.az", 0.01, at_least(0), {}, "m", "Vertical amplitude A_z (eqs 4-5, 13-14)."),
      real("gait.a_theta", 0.0, at_least(0), {}, "rad",
           "Shoulder pitch amplitude A_theta (eqs 9-10)."),
      real("gait.uz", 0.0, at_least(0), {}, "",
           "Double-support band u_z of eqs 13-14: double support while |y1-y2| < u_z."),
      nullable_real("gait.ux", at_least(0), {}, "",
                    "Band u_x of eqs 15-16; null means equal to gait.uz."),

      // Sensory feedback, eqs 17-22.
      boolean("feedback.enabled", false, "Feed the FSR signals into eq 1 (eqs 17-22)."),
      real("feedback.k1", 0.0, {}, {}, "1/N", "Gain of S_v in feed_1 (eq 17)."),
      real("feedback.k2", 0.0, {}, {}, "1/N", "Gain of S_l in feed_1 (eq 17)."),
      real("feedback.k3", 0.0, {}, {}, "1/N", "Gain of S_s in feed_3 (eq 19)."),
      real("feedback.k4", 0.0, {}, {}, "1/N", "Gain of S_v in feed_5 (eq 21)."),
      real("feedback.k5", 0.0, {}, {}, "1/N", "Gain of S_l in feed_5 (eq 21)."),
      real("feedback.mass", 5.5, above(0), {}, "kg", "Robot mass m in S_v = F_L + F_R - m g."),

      // f1, eq 23.
      real("f1.kp", 5.0, at_least(0), {}, "1/s", "Weight k_p of the phase term (paper: 5)."),
      real("f1.ka", 1.0, at_least(0), {}, "", "Weight k_a of the amplitude terms."),
      real("f1.duration", 60.0, above(0), at_most(kMaxF1Time), "tau",
           "Simulated time of the free-running network, in units of tau."),
      real("f1.transient", 20.0, at_least(0), at_most(kMaxF1Time), "tau",
           "Time discarded before measuring, so the Table II start has reached the limit "
           "cycle."),
      real("f1.dt", 0.002, at_least(kMinStep), at_most(0.1), "tau", "RK4 step of the f1 rollout."),
      boolean("f1.mirrored_half", true,
              "Integrate the four-neuron reduction of the free-running CPG (neuron i + 4 "
              "follows neuron i without feed); false integrates all eight neurons."),
      real("f1.penalty", 100.0, {}, {}, "", "Fitness of a network that does not oscillate."),

      // The robot in headless Bullet (f2 and its trace).
      text("sim.model", "", "URDF of the robot; empty is the built-in HSR-IX (sim/models)."),
      real("sim.dt", 0.001, at_least(kMinStep), at_most(0.01), "s", "Physics step."),
      integer("sim.iterations", 20, at_least(1), at_most(10000),
              "Constraint-solver iterations per step (see experiments/README.md for the "
              "convergence study behind 20)."),
      boolean("sim.articulated_warmstarting", true,
              "Start the solver's motor, limit and contact rows of the robot from last step's "
              "impulses (Bullet's SOLVER_USE_ARTICULATED_WARMSTARTING)."),
      boolean("sim.implicit_cone_friction", false,
              "Solve each contact's two friction directions as one cone row (Bullet's default) "
              "instead of two independent rows."),
      boolean("sim.merge_rigid_links", true,
              "Build links behind frozen and fixed joints into their parent's body (one mass, "
              "one compound collider)."),
      boolean("sim.body_contact", false,
              "Links other than the feet collide with the ground (false: only the FSR feet do)."),
      boolean("sim.soft_contact", true,
              "Damped-spring contact under the FSR pads (rigid pads when false)."),
      real("sim.contact_stiffness", 3e4, above(0), {}, "N/m", "Pad contact stiffness."),
      real("sim.contact_damping", 1e3, above(0), {}, "N s/m", "Pad contact damping."),
      real("sim.friction", 1.0, at_least(0), {}, "", "Coulomb friction with the ground."),
      real("sim.leg_bandwidth", 50.0, above(0), {}, "1/s",
           "Position bandwidth of the leg servos (harmonic drives)."),
      real("sim.arm_bandwidth", 20.0, above(0), {}, "1/s",
           "Position bandwidth of the upper-body servos (RC servos)."),
      real("sim.fsr_filter", 0.01, at_least(0), {}, "s",
           "Time constant of the FSR low-pass (a real sensor's RC filter); 0 disables."),
      real("sim.ground_slope", 0.0, above(-0.5), below(0.5), "rad",
           "Slope of the ground along sim.ground_slope_direction (positive: uphill)."),
      real("sim.ground_slope_direction", 0.0, at_least(-7.0), at_most(7.0), "rad",
           "Direction the ground rises towards, from the walking direction towards the "
           "robot's left (0: uphill ahead, pi: downhill ahead)."),
      boolean("sim.freeze_upper_body", true,
              "Build the upper-body joints the gait never moves (all but the shoulder "
              "pitches) as rigid."),

      // The walk that f2 scores (eq 24).
      real("walk.duration", 30.0, above(0), at_most(kOneDay), "s",
           "Walking time after the settle."),
      real("walk.settle", 0.5, at_least(0), at_most(kOneDay), "s",
           "Time holding the CPG's t = 0 pose before the CPG starts."),
      real("walk.ramp", 0.0, at_least(0), {}, "s",
           "Time over which the gait's excursions grow from 0 to full size; 0 starts at "
           "full size."),
      real("walk.push_time", 0.0, at_least(0), {}, "s",
           "When a lateral push starts, after the CPG starts (with walk.push_impulse)."),
      real("walk.push_impulse", 0.0, {}, {}, "N s",
           "Impulse of a lateral push on the pelvis, towards the robot's left; 0: none."),
      real("walk.push_duration", 0.1, above(0), {}, "s", "Time the push is spread over."),
      real("walk.sample_period", 0.01, above(0), at_most(kOneDay), "s",
           "Sampling period of the |pitch| and |roll| sums of eq 24."),
      real("walk.ds_threshold", 0.1, above(0), below(1), "",
           "A foot carries load above this share of m g (double support: both do)."),
      real("walk.fall_height", 0.16, above(0), {}, "m",
           "A fall: the pelvis centre below this height (standing: 0.2695 m)."),
      real("walk.fall_tilt", 0.7853981633974483, above(0), {}, "rad",
           "A fall: the pelvis pitch or roll beyond this (45 degrees)."),
      real("f2.kp", 5.0, at_least(0), {}, "1/rad", "Weight k_p of the pitch sum (paper: 5)."),
      real("f2.kr", 1.0, at_least(0), {}, "1/rad", "Weight k_r of the roll sum (paper: 1)."),
      real("f2.fall_penalty", 1000.0, at_least(0), {}, "",
           "P of eq 24 for a fall: fall_penalty * (2 - time walked / duration)."),

      // Quantum-inspired evolutionary algorithm (Han & Kim 2002).
      integer("qea.population", 10, at_least(1), at_most(10000), "Number of Q-bit individuals."),
      integer("qea.observations", 2, at_least(1), at_most(100), "Observations of each individual."),
      integer("qea.generations", 100, at_least(0), at_most(1e8),
              "Generations after the initial one (Han's MAXGENS)."),
      real("qea.rotation.theta1", 0.0, {}, {}, "pi", "x=0, b=0, f(x) worse than f(B_i)."),
      real("qea.rotation.theta2", 0.0, {}, {}, "pi", "x=0, b=0, f(x) not worse."),
      real("qea.rotation.theta3", 0.01, {}, {}, "pi", "x=0, b=1, f(x) worse."),
      real("qea.rotation.theta4", 0.0, {}, {}, "pi", "x=0, b=1, f(x) not worse."),
      real("qea.rotation.theta5", -0.01, {}, {}, "pi", "x=1, b=0, f(x) worse."),
      real("qea.rotation.theta6", 0.0, {}, {}, "pi", "x=1, b=0, f(x) not worse."),
      real("qea.rotation.theta7", 0.0, {}, {}, "pi", "x=1, b=1, f(x) worse."),
      real("qea.rotation.theta8", 0.0, {}, {}, "pi", "x=1, b=1, f(x) not worse."),
      integer("qea.local_group", 3, at_least(1), at_most(10000),
              "Individuals per local-migration group."),
      integer("qea.local_period", 1, at_least(1), at_most(1e8),
              "Generations between local migrations."),
      integer("qea.global_period", 100, at_least(1), at_most(1e8),
              "Generations between global migrations."),
      real("qea.gamma", 0.0, at_least(0), at_most(1), "",
           "Stop when the mean probability of observing b reaches gamma; 0 disables."),
      real("qea.h_epsilon", 0.0, at_least(0), below(0.5), "",
           "H-epsilon gate: keep |alpha|^2, |beta|^2 in [eps, 1-eps]; 0 disables."),

      // The optimiser: QEA (qea.*), an NLopt algorithm, random search, or QEA then a polish.
      choice("optimizer.kind", "qea", {"qea", "nlopt", "random"},
             "qea: Han & Kim's QEA (qea.*), with optimizer.polish after it if set; nlopt: "
             "optimizer.algorithm over the parameters' [min, max]; random: uniform bit strings."),
      choice("optimizer.algorithm", "GN_CRS2_LM",
             {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "GN_DIRECT", "LN_BOBYQA",
              "LN_NELDERMEAD", "LN_SBPLX", "LN_COBYLA"},
             "NLopt algorithm of optimizer.kind=nlopt (GN_: global, LN_: local from a random "
             "start drawn from the seed)."),
      integer("optimizer.evaluations", 0, at_least(0), at_most(kMaxEvaluations),
              "Evaluation budget of nlopt and random; 0 means QEA's: qea.population x "
              "qea.observations x (qea.generations + 1)."),
      integer("optimizer.population", 0, at_least(0), at_most(kMaxBatch),
              "Population of GN_CRS2_LM, GN_ISRES, GN_ESCH; 0 keeps NLopt's default."),
      real("optimizer.initial_step", 0.0, at_least(0), at_most(1), "",
           "Initial step of the LN_ algorithms as a fraction of each parameter's range; 0 "
           "keeps NLopt's default."),
      integer("optimizer.batch", 0, at_least(0), at_most(kMaxBatch),
              "Candidates per generation of random search; 0 means qea.population x "
              "qea.observations."),
      choice("optimizer.polish", "none", {"none", "LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX"},
             "Local NLopt algorithm that polishes QEA's best solution b after QEA ends "
             "(optimizer.kind=qea only)."),
      integer("optimizer.polish_evaluations", 100, at_least(1), at_most(kMaxEvaluations),
              "Evaluation budget of the polish, on top of QEA's."),
      real("optimizer.polish_step", 0.01, above(0), at_most(1), "",
           "Initial step of the polish as a fraction of each parameter's range."),

      // Evaluators.
      presentation(choice("evaluator.kind", "local", {"local", "dds"},
                          "Where candidates are evaluated: this process, or `evocpg worker` "
                          "processes over Cyclone DDS.")),
      presentation(integer("evaluator.jobs", 0, at_least(0), at_most(1024),
                           "Worker threads of the local evaluator; 0 means every core.")),
      presentation(integer("evaluator.domain", 0, at_least(0), at_most(230),
                           "DDS domain id of the master and its workers.")),
      presentation(text("evaluator.dds_config", "",
                        "Cyclone DDS XML configuration file; empty uses CYCLONEDDS_URI.")),
      presentation(integer("evaluator.min_workers", 1, at_least(1), at_most(10000),
                           "DDS workers to wait for before the first generation.")),
      presentation(integer("evaluator.spawn", 0, at_least(0), at_most(256),
                           "Local `evocpg worker` processes the master starts and stops.")),
      presentation(real("evaluator.lease", 1.0, above(0), at_most(3600), "s",
                        "Liveliness lease of DDS workers: a silent worker's tasks are "
                        "re-queued after it.")),
      presentation(integer("evaluator.max_attempts", 3, at_least(1), at_most(1000),
                           "Distinct DDS workers that had started a task it may be lost on "
                           "before it is FAILED.")),
      presentation(real("evaluator.timeout_factor", 10.0, at_least(1), at_most(1000), "",
                        "A DDS worker is hung after this many times the longest evaluation "
                        "without a result.")),
      presentation(real("evaluator.timeout_min", 2.0, above(0), at_most(kOneDay), "s",
                        "Lower bound of the hung-worker timeout.")),
      presentation(real("evaluator.initial_timeout", 60.0, above(0), at_most(kOneDay), "s",
                        "Hung-worker timeout before any evaluation time has been observed.")),

      // Benchmark objectives that check the optimiser.
      boolean("dejong.noise", true, "Gaussian noise of De Jong F4 (seeded per candidate)."),
      text("knapsack.instance", "",
           "File of 'weight profit' lines; empty generates Han & Kim's instance."),
      integer("knapsack.items", 100, at_least(1), at_most(10000), "Items of a generated instance."),
      integer("knapsack.instance_seed", 1, at_least(0), {}, "Seed of a generated instance."),
      real("knapsack.capacity", 0.0, at_least(0), {}, "",
           "Knapsack capacity; 0 means half the total weight."),

      // evocpg trace.
      presentation(
          real("trace.duration", 10.0, above(0), at_most(kOneDay), "s", "Length of a trace.")),
      presentation(integer("trace.every", 10, at_least(1), at_most(1e9),
                           "Write every n-th integration step.")),
  };
}

CountTerm sum_of(std::vector<std::string> keys, double offset = 0.0) {
  return {.summed = std::move(keys), .offset = offset, .divides = false};
}
CountTerm over(std::string key) {
  return {.summed = {std::move(key)}, .offset = 0.0, .divides = true};
}
CountLimit at_most_count(std::string what, std::vector<CountTerm> terms, double max) {
  return {.what = std::move(what),
          .terms = std::move(terms),
          .min = {},
          .max = max,
          .when_key = {},
          .when_value = {}};
}

std::vector<CountLimit> all_count_limits() {
  const CountTerm walk_time = sum_of({"walk.settle", "walk.duration"});
  CountLimit knapsack_qbits =
      at_most_count("Q-bits of a knapsack population",
                    {sum_of({"qea.population"}), sum_of({"knapsack.items"})}, kMaxQbits);
  knapsack_qbits.when_key = "objective";
  knapsack_qbits.when_value = "knapsack";
  // With no sample, eq 24's sums are 0: a perfect fitness for any walk that stands.
  CountLimit samples = at_most_count("samples of eq 24's sums in a walk",
                                     {sum_of({"walk.duration"}), over("walk.sample_period")}, 0.0);
  samples.max.reset();
  samples.min = 1.0;
  return {
      at_most_count("control steps of a walk", {walk_time, over("cpg.dt")}, kMaxControlSteps),
      at_most_count("physics steps of a walk", {walk_time, over("sim.dt")}, kMaxPhysicsSteps),
      samples,
      at_most_count("steps of the f1 rollout", {sum_of({"f1.duration"}), over("f1.dt")},
                    kMaxStoredSamples),
      at_most_count("rows of a trace", {sum_of({"trace.duration"}), over("cpg.dt")},
                    kMaxStoredSamples),
      at_most_count("candidates per generation",
                    {sum_of({"qea.population"}), sum_of({"qea.observations"})}, kMaxBatch),
      at_most_count("evaluations of a QEA run",
                    {sum_of({"qea.population"}), sum_of({"qea.observations"}),
                     sum_of({"qea.generations"}, 1.0)},
                    kMaxEvaluations),
      knapsack_qbits,
  };
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

Schema::Schema(std::vector<FieldSpec> fields, std::vector<CountLimit> count_limits)
    : fields_(std::move(fields)), count_limits_(std::move(count_limits)) {}

const FieldSpec* Schema::find(std::string_view path) const {
  for (const auto& field : fields_) {
    if (field.path == path) return &field;
  }
  return nullptr;
}

bool Schema::is_section(std::string_view prefix) const {
  return std::any_of(fields_.begin(), fields_.end(), [&](const FieldSpec& f) {
    return f.path.size() > prefix.size() && f.path.compare(0, prefix.size(), prefix) == 0 &&
           f.path[prefix.size()] == '.';
  });
}

std::string Schema::closest(std::string_view path) const {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& field : fields_) {
    const std::size_t d = edit_distance(path, field.path);
    if (d < best_distance) {
      best_distance = d;
      best = field.path;
    }
  }
  // A hint that needs more edits than a third of the key is noise.
  return best_distance * 3 <= path.size() ? best : std::string{};
}

const Schema& evocpg_schema() {
  static const Schema schema(all_fields(), all_count_limits());
  return schema;
}

}  // namespace evocpg::config
