#pragma once

#include <string>

namespace evocpg::config {

// The dotted key path (e.g. "cpg.tau") of the value being read when YAML parsing of `text`
// fails, or "" when it fails outside any key (or does not fail): a syntax error deep in a
// file can then name the key it belongs to.
std::string key_path_at_syntax_error(const std::string& text);

}  // namespace evocpg::config
