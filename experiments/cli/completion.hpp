#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/config/schema.hpp"

namespace evocpg::cli {

// What the word being typed can become: `words` are the command line after the program's name,
// the last one the word under the cursor (empty after a space). Subcommands and options of
// the command reached, and for a command taking a config, after its file, `key=` of every
// config key and `key=value` of a key's choices. Empty where a file name is expected: the
// shell then completes files.
std::vector<std::string> complete_words(const CLI::App& app, const config::Schema& schema,
                                        const std::vector<std::string>& words);

}  // namespace evocpg::cli
