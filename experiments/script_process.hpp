#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace evocpg {

// Runs one of evocpg's scripts (scripts/*.py: the interpreter its #! line names) with
// `arguments`, writing to this process's stdout and stderr, in a process group of its own (a
// terminal's Ctrl-C reaches evocpg, not the script), and waits for it to end. None when
// it exited with status 0, else why it did not ("exit status 1", the reason it could not start).
std::optional<std::string> run_script(const std::filesystem::path& script,
                                      const std::vector<std::string>& arguments);

}  // namespace evocpg
