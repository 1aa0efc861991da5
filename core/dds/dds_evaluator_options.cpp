#include "core/dds/dds_evaluator_options.hpp"

#include <filesystem>
#include <string>
#include <string_view>

#include "core/config/config_error.hpp"
#include "core/dds/cyclone_config.hpp"

namespace evocpg::dds {

namespace {

// A directory held by `key`, relative to the config file that set it (as existing_file
// resolves a file).
std::filesystem::path existing_directory(const config::Config& config, std::string_view key) {
  const std::filesystem::path given = config.text(key);
  const config::Location& at = config.where(key);
  const bool from_file = at.source != "command line" && at.source != "default";
  const std::filesystem::path resolved =
      given.is_relative() && from_file ? std::filesystem::path(at.source).parent_path() / given
                                       : given;
  if (!std::filesystem::is_directory(resolved)) {
    throw config::ConfigError(at, std::string(key), "directory not found: " + resolved.string());
  }
  return std::filesystem::absolute(resolved);
}

}  // namespace

DdsEvaluatorOptions DdsEvaluatorOptions::from_config(const config::Config& config) {
  DdsEvaluatorOptions options;
  options.domain = static_cast<int>(config.integer("evaluator.domain"));
  if (!config.text("evaluator.dds_config").empty()) {
    options.dds_config = cyclone_config_of_file(config.existing_file("evaluator.dds_config"));
  }
  if (!config.text("evaluator.security").empty()) {
    options.security = existing_directory(config, "evaluator.security");
  }
  options.min_workers = static_cast<int>(config.integer("evaluator.min_workers"));
  options.discovery_timeout_s = config.real("evaluator.discovery_timeout");
  options.lease_s = config.real("evaluator.lease");
  options.max_attempts = static_cast<int>(config.integer("evaluator.max_attempts"));
  options.timeout_factor = config.real("evaluator.timeout_factor");
  options.timeout_min_s = config.real("evaluator.timeout_min");
  options.initial_timeout_s = config.real("evaluator.initial_timeout");
  options.backups = config.boolean("evaluator.backups");
  options.backup_after = config.real("evaluator.backup_after");
  options.verify = config.real("evaluator.verify");
  return options;
}

}  // namespace evocpg::dds
