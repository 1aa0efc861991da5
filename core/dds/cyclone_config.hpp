#pragma once

#include <filesystem>
#include <string>

namespace evocpg::dds {

// Master and worker take Cyclone's configuration alike: a file given to evocpg
// (evaluator.dds_config, `evocpg worker --dds-config`) is used instead of CYCLONEDDS_URI;
// without one Cyclone reads CYCLONEDDS_URI, and without that it runs on its defaults.

// The configuration string create_participant takes for `file`: a file:// URI of its absolute
// path, so that a participant made after a change of directory reads the same file. Inline:
// the run library resolves evaluator.dds_config with it in a build without DDS too.
inline std::string cyclone_config_of_file(const std::filesystem::path& file) {
  return "file://" + std::filesystem::absolute(file).string();
}

// Which configuration a participant given `dds_config` (empty: none given) runs on, as a
// message names it: the file, CYCLONEDDS_URI's value, or none.
std::string describe_cyclone_config(const std::string& dds_config);

}  // namespace evocpg::dds
