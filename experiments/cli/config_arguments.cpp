#include <fmt/format.h>

#include <optional>

#include "core/config/command_line_sweep.hpp"
#include "core/config/config_error.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/cli/commands.hpp"
#include "run/evocpg_schema.hpp"
#include "run/run_status.hpp"

namespace evocpg::cli {

void add_config_arguments(CLI::App& command, ConfigArgs& args) {
  command.add_option("config", args.config, "YAML config file")->required();
  command.add_option("overrides", args.overrides,
                     "key=value overrides, validated like the file (e.g. cpg.tau=1.7)");
}

void add_config_or_run_arguments(CLI::App& command, ConfigArgs& args, CandidateArgs& candidate) {
  command
      .add_option("config", args.config,
                  "YAML config file, or a run directory: its stored config with the values of "
                  "its best candidate (or of --generation/--candidate)")
      ->required();
  command.add_option("overrides", args.overrides,
                     "key=value overrides, validated like the file (e.g. cpg.tau=1.7)");
  CLI::Option* generation =
      command
          .add_option("--generation", candidate.generation,
                      "Of a run directory: the best candidate of this generation (0: the "
                      "initial population) instead of the run's best")
          ->check(CLI::NonNegativeNumber);
  command
      .add_option("--candidate", candidate.candidate,
                  "Of a run directory: this candidate (its index in the generation) of "
                  "--generation")
      ->needs(generation);
}

namespace {

// The command-line override of `key` whose value Hydra's grammar makes a list, if any.
std::optional<std::string> swept_override(const std::vector<std::string>& overrides,
                                          const std::string& key) {
  for (const std::string& assignment : overrides) {
    if (assignment.compare(0, key.size() + 1, key + "=") != 0) continue;
    try {
      if (!config::split_command_line_sweep({assignment}).axes.empty()) return assignment;
    } catch (const config::ConfigError&) {
      // An empty value between commas: no sweep either, and the refusal stays as it is.
    }
  }
  return std::nullopt;
}

}  // namespace

config::Config load_config_file(const ConfigArgs& args) {
  try {
    return config::Config::load(args.config, args.overrides, evocpg_schema());
  } catch (const config::ConfigError& e) {
    if (e.where().source != "command line") throw;
    const std::optional<std::string> swept = swept_override(args.overrides, e.key());
    if (!swept) throw;
    throw config::ConfigError(e.where(), e.key(),
                              fmt::format("{} (to sweep it, use evocpg sweep {} {} --out DIR)",
                                          e.problem(), args.config, *swept));
  }
}

NamedConfig load_named_config(const ConfigArgs& args, const CandidateArgs& candidate) {
  const std::filesystem::path named = args.config;
  std::error_code error;
  if (std::filesystem::is_directory(named, error) && store::holds_run(named)) {
    const config::Config stored = stored_config(named, args.overrides);
    const StoredCandidate chosen =
        find_stored_candidate(named, stored, {candidate.generation, candidate.candidate});
    // A benchmark's values are its own space's, not config keys: its config stays as stored.
    const bool over_config_keys = !stored.parameters().empty();
    return {over_config_keys ? with_candidate(stored, chosen) : stored, chosen};
  }
  if (std::filesystem::is_directory(named, error) && is_sweep_directory(named)) {
    throw UsageError(args.config +
                     " is a sweep directory; name one of its points' run directories (evocpg "
                     "show " +
                     args.config + " lists them)");
  }
  if (candidate.generation) {
    throw UsageError("--generation and --candidate choose an evaluation of a run directory; " +
                     args.config + " is not one");
  }
  return {config::Config::load(named, args.overrides, evocpg_schema()), std::nullopt};
}

}  // namespace evocpg::cli
