#pragma once

#include <string>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"

namespace evocpg {

// Reads the settings of one pagmo algorithm (`pagmo.<algorithm>.*`) from a config, and refuses
// one at its key.
class PagmoSettingsReader {
 public:
  PagmoSettingsReader(const config::Config& config, std::string algorithm)
      : config_(config), prefix_("pagmo." + std::move(algorithm) + ".") {}

  double real(const std::string& name) const { return config_.real(prefix_ + name); }
  unsigned count(const std::string& name) const {
    return static_cast<unsigned>(config_.integer(prefix_ + name));
  }
  bool boolean(const std::string& name) const { return config_.boolean(prefix_ + name); }
  std::string text(const std::string& name) const { return config_.text(prefix_ + name); }
  // pagmo's -1 means "set from the problem's dimension"; any other value must lie in [0, 1]
  // (cmaes.cpp's constructor).
  double automatic_or_fraction(const std::string& name) const {
    const double value = real(name);
    if (value != -1.0 && !(value >= 0.0 && value <= 1.0))
      refuse(name, "-1 (automatic) or a value in [0, 1]");
    return value;
  }
  // As automatic_or_fraction, without 0: xnes.cpp's constructor refuses a rate or width of 0,
  // with which its search would not move.
  double automatic_or_positive_fraction(const std::string& name) const {
    const double value = real(name);
    if (value != -1.0 && !(value > 0.0 && value <= 1.0))
      refuse(name, "-1 (automatic) or a value in (0, 1]");
    return value;
  }
  [[noreturn]] void refuse(const std::string& name, const std::string& what) const {
    throw config::ConfigError(config_.where(prefix_ + name), prefix_ + name, "must be " + what);
  }
  const config::Config& config() const { return config_; }

 private:
  const config::Config& config_;
  std::string prefix_;
};

}  // namespace evocpg
