#pragma once

#include <stdexcept>
#include <string>

#include "core/config/value.hpp"

namespace evocpg::config {

// Bad input in a config file or an override: carries the place and the key so the command
// line can print "file:line:col: key: what is wrong" and exit with status 2.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(Location where, std::string key, const std::string& problem);

  const Location& where() const { return where_; }
  const std::string& key() const { return key_; }
  // What is wrong, without the place and the key.
  const std::string& problem() const { return problem_; }

 private:
  Location where_;
  std::string key_;
  std::string problem_;
};

}  // namespace evocpg::config
