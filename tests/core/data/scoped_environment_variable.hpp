#pragma once

#include <stdlib.h>

#include <string>
#include <utility>

namespace evocpg::testing {

// Sets an environment variable for one test, and unsets it after.
class ScopedEnvironmentVariable {
 public:
  ScopedEnvironmentVariable(std::string name, const std::string& value) : name_(std::move(name)) {
    setenv(name_.c_str(), value.c_str(), 1);
  }
  ~ScopedEnvironmentVariable() { unsetenv(name_.c_str()); }
  ScopedEnvironmentVariable(const ScopedEnvironmentVariable&) = delete;
  ScopedEnvironmentVariable& operator=(const ScopedEnvironmentVariable&) = delete;

 private:
  std::string name_;
};

}  // namespace evocpg::testing
