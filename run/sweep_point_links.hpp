#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace evocpg {

// A sweep point's directory is its config hash; beside it in the sweep directory a symbolic
// link names it by its swept values, so that a listing of the directory shows them.

// The link's name: the swept values in Hydra's override form, `seed=1,cpg.tau=0.8`, with a
// '/' in a value written %2F and a '%' %25, so that distinct points keep distinct names. None
// when that is longer than a file name may be.
std::optional<std::string> sweep_point_link_name(
    const std::vector<std::pair<std::string, std::string>>& values);

// Makes `sweep_directory`/<link name> a relative link to `run_name`, the point's directory
// beside it. A link that names it already is left as it is; one that names another directory
// (of an earlier sweep of other settings into the same directory) is replaced at once; a
// file or directory of that name that is no link is left alone. A link that cannot be made
// is a warning: the point runs without it.
void link_sweep_point(const std::filesystem::path& sweep_directory, const std::string& run_name,
                      const std::vector<std::pair<std::string, std::string>>& values);

}  // namespace evocpg
