#pragma once

#include <nlopt.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace evocpg {

// Owns one nlopt_opt of the NLopt C API (destroyed with nlopt_destroy). The C API is used
// rather than nlopt.hpp because the objective callback must never throw through NLopt's C
// code; failures of the setters become std::runtime_error naming the call.
class NloptHandle {
 public:
  NloptHandle(nlopt_algorithm algorithm, unsigned dimension);

  nlopt_opt get() const { return opt_.get(); }

  void set_bounds(const std::vector<double>& lower, const std::vector<double>& upper);
  void set_max_evaluations(int evaluations);
  void set_population(unsigned population);
  void set_initial_step(const std::vector<double>& step);
  void set_min_objective(nlopt_func objective, void* data);

 private:
  struct Destroy {
    void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
  };
  std::unique_ptr<std::remove_pointer_t<nlopt_opt>, Destroy> opt_;
};

// The derivative-free algorithms optimizer.algorithm may name, in NLopt's spelling without
// the NLOPT_ prefix ("GN_CRS2_LM").
const std::vector<std::string>& supported_nlopt_algorithms();
// Throws std::invalid_argument for a name not in supported_nlopt_algorithms().
nlopt_algorithm nlopt_algorithm_named(std::string_view name);
// "XTOL_REACHED", "MAXEVAL_REACHED", ... for a result code.
std::string nlopt_result_name(nlopt_result result);

}  // namespace evocpg
