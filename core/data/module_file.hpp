#pragma once

#include <filesystem>
#include <string>

namespace evocpg {

// Where one of evocpg's loadable modules is (lib/evocpg/<file>, opened with dlopen when first
// needed), found as data_directory() finds the data: beside an installed program's bin/,
// wherever the prefix was moved; in the build tree a program was built in; for a user's program
// linking the installed libraries, the prefix evocpg was configured for, then the Debian
// package's. EVOCPG_MODULE_DIR overrides all.
// Throws std::runtime_error naming the places looked at when none holds the file.
std::filesystem::path module_file(const std::string& file);

}  // namespace evocpg
