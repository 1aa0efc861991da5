#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

void add_config_arguments(CLI::App& command, ConfigArgs& args) {
  command.add_option("config", args.config, "YAML config file")->required();
  command.add_option("overrides", args.overrides,
                     "key=value overrides, validated like the file (e.g. cpg.tau=1.7)");
}

}  // namespace evocpg::cli
