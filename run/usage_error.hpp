#pragma once

#include <stdexcept>

namespace evocpg {

// A request that cannot be carried out as given, such as an evaluator this build lacks or
// an option without its argument (exit status 2, like a config error).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace evocpg
