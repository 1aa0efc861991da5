// `evocpg config reference|check|show`: the keys a config may set, and a config validated or
// printed without running it.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <string_view>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/schema_reference.hpp"
#include "core/config/sweep_expansion.hpp"
#include "experiments/cli/commands.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evaluator_provider.hpp"
#include "run/evocpg_schema.hpp"
#include "run/key_use.hpp"
#include "run/usage_error.hpp"

namespace evocpg::cli {

void add_config(CLI::App& app, ConfigCommandArgs& args) {
  CLI::App* config = app.add_subcommand("config", "The config keys; a config checked or shown");
  config->require_subcommand(1);
  CLI::App* reference = config->add_subcommand(
      "reference", "Every key: section, type, default, range, unit and meaning");
  reference->add_flag("--markdown", args.markdown, "As docs/config.md has it");
  reference->add_option("sections", args.sections,
                        "Only these sections (cpg, qea, ...; top for the top-level keys)");
  reference->callback([&args] { args.name = "reference"; });
  CLI::App* check = config->add_subcommand(
      "check", "Validate a config as a run would, without running it (exit 2 if invalid)");
  add_config_arguments(*check, args);
  check
      ->add_option("--for", args.purpose,
                   "run: an optimisation (evocpg run, sweep); eval: one evaluation of the "
                   "config's own values (evocpg eval, trace), which needs no parameters: section")
      ->check(CLI::IsMember({"run", "eval"}))
      ->capture_default_str();
  check->callback([&args] { args.name = "check"; });
  CLI::App* show = config->add_subcommand(
      "show", "The effective config: the file and overrides with every default filled in");
  add_config_or_run_arguments(*show, args, args);
  show->add_flag("--all", args.all,
                 "Every section, also those nothing the config runs reads (another "
                 "objective's, the engine it does not walk in)");
  show->callback([&args] { args.name = "show"; });
}

namespace {

// Everything a run (or an evaluation) refuses before its first evaluation: the keys, the
// sweep's values, the objective's settings, and for a run the optimiser's and the evaluator's.
void check_usable(const config::Config& config, const std::string& purpose) {
  const Problem problem = make_problem(config);
  if (purpose == "eval") return;
  (void)make_optimizer(config, problem);
  EvaluatorProvider::check(config);
}

}  // namespace

int config_command(const ConfigCommandArgs& args) {
  const config::Schema& schema = evocpg_schema();
  if (args.name == "reference") {
    try {
      fmt::print("{}", config::schema_reference(schema,
                                                args.markdown ? config::ReferenceFormat::markdown
                                                              : config::ReferenceFormat::text,
                                                args.sections));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("config reference: ") + e.what());
    }
    return 0;
  }
  if (args.name == "show") {
    const config::Config config = load_named_config(args, args).config;
    const std::vector<std::string> unread =
        args.all ? std::vector<std::string>{} : unread_sections(config);
    fmt::print("{}", config.shown_yaml([&unread](std::string_view path) {
      const std::string_view section = path.substr(0, path.find('.'));
      return std::find(unread.begin(), unread.end(), section) == unread.end();
    }));
    if (!unread.empty()) {
      fmt::print("# Not shown, as nothing this config runs reads them (--all shows them): {}\n",
                 fmt::join(unread, ", "));
    }
    return 0;
  }
  const config::Config config = load_config_file(args);
  const std::vector<config::SweepPoint> points = config::expand_sweep(config);
  for (const config::SweepPoint& point : points) check_usable(point.config, args.purpose);
  check_keys_in_use(points.front().config);
  fmt::print("{}: valid for {}, objective {}, {} optimised parameter(s){}, config {}\n",
             args.config, args.purpose, config.text("objective"), config.parameters().size(),
             config.sweep().empty() ? "" : fmt::format(", {} sweep points", points.size()),
             config.hash());
  return 0;
}

}  // namespace evocpg::cli
