// A user's own objective, in one file: the shifted sphere sum (x_i - c)^2, minimised over
// sphere.dimensions variables in [-sphere.bound, sphere.bound]. The objective declares its
// config section itself; evocpg's schema, command line, evaluators and DDS workers take it
// as they take f1 or f2. This program is evocpg with one more objective registered:
//   evocpg-sphere run examples/sphere_objective/sphere.yaml
#include <cmath>
#include <memory>
#include <string>

#include "core/config/key_declarations.hpp"
#include "experiments/cli/command_line.hpp"
#include "objectives/objective_registry.hpp"

namespace {

class SphereObjective final : public evocpg::Objective {
 public:
  explicit SphereObjective(double center) : center_(center) {}

  // A pure function of the values: what lets evocpg farm it out and resume it bit for bit.
  evocpg::Evaluation evaluate(std::span<const double> x, std::uint64_t /*seed*/,
                              const evocpg::Cancellation& /*cancellation*/) const override {
    double sum = 0.0;
    for (const double value : x) sum += (value - center_) * (value - center_);
    return {sum, evocpg::EvalStatus::ok, "", {}};
  }
  double failure_fitness() const override { return HUGE_VAL; }

 private:
  double center_;
};

evocpg::ObjectiveType sphere() {
  using namespace evocpg::config::declare;
  return {
      .name = "sphere",
      .summary = "the sum of (x_i - sphere.center)^2 (examples/sphere_objective)",
      .keys = {integer("sphere.dimensions", 4, at_least(1), at_most(1000), "Variables x_i."),
               real("sphere.bound", 5.12, above(0), {}, "", "Each x_i lies in [-bound, bound]."),
               real("sphere.center", 1.0, {}, {}, "", "Where the minimum 0 lies, in each x_i."),
               integer("sphere.bits", 16, at_least(1), at_most(32), "Bits per variable.")},
      .count_limits = {},
      .make =
          [](const evocpg::config::Config& config) {
            evocpg::require_no_parameters(config);  // its search space is its own
            evocpg::Problem problem;
            const double bound = config.real("sphere.bound");
            const int bits = static_cast<int>(config.integer("sphere.bits"));
            for (int i = 1; i <= config.integer("sphere.dimensions"); ++i) {
              std::string name = "x";
              name += std::to_string(i);
              problem.space.parameters.push_back({std::move(name), -bound, bound, bits});
            }
            problem.objective = std::make_unique<SphereObjective>(config.real("sphere.center"));
            problem.minimize = true;
            return problem;
          },
  };
}

}  // namespace

int main(int argc, char** argv) {
  evocpg::objective_registry().add(sphere());
  return evocpg::cli::run_command_line(argc, argv);
}
