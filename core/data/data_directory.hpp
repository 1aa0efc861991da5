#pragma once

#include <filesystem>

namespace evocpg {

// Where evocpg's shared files are: the robot model (sim/models/), the configs (configs/) and
// the plotting scripts (scripts/), laid out as in the source repository. A program run from
// its build tree reads the tree it was built from; an installed one reads <prefix>/share/evocpg
// beside its bin/, wherever the prefix was moved; a program of a user linking the installed
// libraries reads the prefix evocpg was configured for, or the Debian package's.
// EVOCPG_DATA_DIR overrides all.
// Throws std::runtime_error naming the places looked at when none holds the robot model.
std::filesystem::path data_directory();

// The robot the configs walk unless sim.model names another URDF.
std::filesystem::path builtin_robot_model();

}  // namespace evocpg
