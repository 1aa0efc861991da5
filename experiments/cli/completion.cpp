// `evocpg complete -- WORDS...`, asked by scripts/evocpg-completion.bash at each <Tab>, so that
// completion follows the program it completes (its subcommands, options and config keys)
// without a generated script to keep in step.
#include "experiments/cli/completion.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "experiments/cli/commands.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::cli {

namespace {

const CLI::App* subcommand_named(const CLI::App& command, const std::string& name) {
  const auto found = command.get_subcommands(
      [&](const CLI::App* sub) { return sub->get_name() == name && !sub->get_group().empty(); });
  return found.empty() ? nullptr : found.front();
}

const CLI::Option* option_named(const CLI::App& command, const std::string& word) {
  const auto found = command.get_options([&](const CLI::Option* option) {
    return option->nonpositional() && option->check_name(word);
  });
  return found.empty() ? nullptr : found.front();
}

bool takes_overrides(const CLI::App& command) {
  const auto found = command.get_options([](const CLI::Option* option) {
    return option->get_positional() && option->get_name(true) == "overrides";
  });
  return !found.empty();
}

void add_matching(std::vector<std::string>& out, const std::string& candidate,
                  const std::string& typed) {
  if (candidate.starts_with(typed)) out.push_back(candidate);
}

std::vector<std::string> config_assignments(const config::Schema& schema,
                                            const std::string& typed) {
  std::vector<std::string> out;
  const std::size_t equals = typed.find('=');
  if (equals == std::string::npos) {
    for (const config::FieldSpec& field : schema.fields())
      add_matching(out, field.path + "=", typed);
    return out;
  }
  const config::FieldSpec* field = schema.find(typed.substr(0, equals));
  if (field == nullptr) return out;
  const std::string key = field->path + "=";
  if (field->kind == config::Kind::choice) {
    for (const std::string& choice : field->choices) add_matching(out, key + choice, typed);
  } else if (field->kind == config::Kind::boolean) {
    add_matching(out, key + "true", typed);
    add_matching(out, key + "false", typed);
  }
  return out;
}

}  // namespace

std::vector<std::string> complete_words(const CLI::App& app, const config::Schema& schema,
                                        const std::vector<std::string>& words) {
  if (words.empty()) return {};
  const CLI::App* command = &app;
  bool value_expected = false;
  int positionals = 0;
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    const std::string& word = words[i];
    if (value_expected) {
      value_expected = false;
    } else if (word.starts_with("-")) {
      const CLI::Option* option = option_named(*command, word.substr(0, word.find('=')));
      value_expected =
          option != nullptr && option->get_type_size() > 0 && word.find('=') == std::string::npos;
    } else if (const CLI::App* sub = subcommand_named(*command, word); sub && positionals == 0) {
      command = sub;
    } else {
      ++positionals;
    }
  }
  if (value_expected) return {};
  const std::string& typed = words.back();
  std::vector<std::string> out;
  if (typed.starts_with("-")) {
    for (const CLI::Option* option : command->get_options()) {
      for (const std::string& name : option->get_lnames()) add_matching(out, "--" + name, typed);
      for (const std::string& name : option->get_snames()) add_matching(out, "-" + name, typed);
    }
  } else if (takes_overrides(*command) && positionals > 0) {
    out = config_assignments(schema, typed);
  } else if (positionals == 0) {
    for (const CLI::App* sub : command->get_subcommands([](const CLI::App*) { return true; })) {
      if (!sub->get_group().empty()) add_matching(out, sub->get_name(), typed);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void add_complete(CLI::App& app, CompleteArgs& args) {
  CLI::App* command = app.add_subcommand("complete", "Candidates for the shell's completion");
  command->group("");  // not a user's command: left out of --help
  command->add_option("words", args.words, "The command line after 'evocpg', last the word typed");
}

int complete_command(const CLI::App& app, const CompleteArgs& args) {
  for (const std::string& candidate : complete_words(app, evocpg_schema(), args.words)) {
    fmt::print("{}\n", candidate);
  }
  return 0;
}

}  // namespace evocpg::cli
