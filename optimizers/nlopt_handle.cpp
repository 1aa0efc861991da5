#include "optimizers/nlopt_handle.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace evocpg {

namespace {

const std::vector<std::pair<std::string, nlopt_algorithm>>& algorithm_table() {
  // Global ones need finite bounds (every parameter has them); local ones start from a point.
  static const std::vector<std::pair<std::string, nlopt_algorithm>> table = {
      {"GN_CRS2_LM", NLOPT_GN_CRS2_LM},
      {"GN_ISRES", NLOPT_GN_ISRES},
      {"GN_ESCH", NLOPT_GN_ESCH},
      {"GN_DIRECT_L", NLOPT_GN_DIRECT_L},
      {"GN_DIRECT", NLOPT_GN_DIRECT},
      {"LN_BOBYQA", NLOPT_LN_BOBYQA},
      {"LN_NELDERMEAD", NLOPT_LN_NELDERMEAD},
      {"LN_SBPLX", NLOPT_LN_SBPLX},
      {"LN_COBYLA", NLOPT_LN_COBYLA},
  };
  return table;
}

void check(nlopt_result result, const char* call) {
  if (result < 0) {
    throw std::runtime_error(std::string(call) + " failed: " + nlopt_result_name(result));
  }
}

}  // namespace

NloptHandle::NloptHandle(nlopt_algorithm algorithm, unsigned dimension)
    : opt_(nlopt_create(algorithm, dimension)) {
  if (!opt_) throw std::runtime_error("nlopt_create failed (out of memory)");
}

void NloptHandle::set_bounds(const std::vector<double>& lower, const std::vector<double>& upper) {
  check(nlopt_set_lower_bounds(get(), lower.data()), "nlopt_set_lower_bounds");
  check(nlopt_set_upper_bounds(get(), upper.data()), "nlopt_set_upper_bounds");
}

void NloptHandle::set_max_evaluations(int evaluations) {
  check(nlopt_set_maxeval(get(), evaluations), "nlopt_set_maxeval");
}

void NloptHandle::set_population(unsigned population) {
  check(nlopt_set_population(get(), population), "nlopt_set_population");
}

void NloptHandle::set_initial_step(const std::vector<double>& step) {
  check(nlopt_set_initial_step(get(), step.data()), "nlopt_set_initial_step");
}

void NloptHandle::set_min_objective(nlopt_func objective, void* data) {
  check(nlopt_set_min_objective(get(), objective, data), "nlopt_set_min_objective");
}

const std::vector<std::string>& supported_nlopt_algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const auto& [name, algorithm] : algorithm_table()) result.push_back(name);
    return result;
  }();
  return names;
}

nlopt_algorithm nlopt_algorithm_named(std::string_view name) {
  const auto& table = algorithm_table();
  const auto found = std::find_if(table.begin(), table.end(),
                                  [name](const auto& entry) { return entry.first == name; });
  if (found == table.end()) {
    throw std::invalid_argument("unknown NLopt algorithm '" + std::string(name) + "'");
  }
  return found->second;
}

std::string nlopt_result_name(nlopt_result result) {
  switch (result) {
    case NLOPT_FAILURE:
      return "FAILURE";
    case NLOPT_INVALID_ARGS:
      return "INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP:
      return "FORCED_STOP";
    case NLOPT_SUCCESS:
      return "SUCCESS";
    case NLOPT_STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED:
      return "FTOL_REACHED";
    case NLOPT_XTOL_REACHED:
      return "XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    default:
      return "result " + std::to_string(static_cast<int>(result));
  }
}

}  // namespace evocpg
