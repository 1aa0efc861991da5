#pragma once

namespace evocpg::cli {

// The evocpg command line: parses argv, runs the subcommand, and returns the exit status (0,
// 2 for bad input, 130 for an interrupted run, 1 for anything else). A program with
// objectives of its own adds them to objective_registry() first, then calls this.
int run_command_line(int argc, char** argv);

}  // namespace evocpg::cli
