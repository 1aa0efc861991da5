#include "core/dist/dds_evaluator_options.hpp"

#include <filesystem>

namespace evocpg::dist {

DdsEvaluatorOptions DdsEvaluatorOptions::from_config(const config::Config& config) {
  DdsEvaluatorOptions options;
  options.domain = static_cast<int>(config.integer("evaluator.domain"));
  if (!config.text("evaluator.dds_config").empty()) {
    const std::filesystem::path file = config.existing_file("evaluator.dds_config");
    options.dds_config = "file://" + std::filesystem::absolute(file).string();
  }
  options.min_workers = static_cast<int>(config.integer("evaluator.min_workers"));
  options.lease_s = config.real("evaluator.lease");
  options.max_attempts = static_cast<int>(config.integer("evaluator.max_attempts"));
  options.timeout_factor = config.real("evaluator.timeout_factor");
  options.timeout_min_s = config.real("evaluator.timeout_min");
  options.initial_timeout_s = config.real("evaluator.initial_timeout");
  options.backups = config.boolean("evaluator.backups");
  options.backup_after = config.real("evaluator.backup_after");
  return options;
}

}  // namespace evocpg::dist
