#pragma once

#include <map>
#include <string>

#include "core/config/value.hpp"

namespace evocpg::config {

// The key paths a document has written so far. yaml-cpp keeps every entry of a mapping, a
// repeated key too, and `cpg.tau` beside `cpg: {tau}` is the same key twice: each key path
// may be written once per document.
class WrittenKeys {
 public:
  // Throws ConfigError at `where` naming the first place when `path` was written before.
  void note(const std::string& path, const Location& where);

 private:
  std::map<std::string, Location> first_written_;
};

}  // namespace evocpg::config
