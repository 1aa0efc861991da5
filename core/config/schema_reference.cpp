#include "core/config/schema_reference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <vector>

namespace evocpg::config {

namespace {

std::string section_of(const std::string& path) {
  const std::size_t dot = path.find('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string number(double value) {
  return fmt::format("{}", value);
}

std::string default_description(const FieldSpec& field) {
  if (std::holds_alternative<std::monostate>(field.default_value)) return "null";
  if (const auto* text = std::get_if<std::string>(&field.default_value)) {
    return text->empty() ? "\"\"" : *text;
  }
  if (const auto* real = std::get_if<double>(&field.default_value)) return number(*real);
  return to_text(field.default_value);
}

// Sections in the order their first key was declared; the top-level keys first.
std::vector<std::pair<std::string, std::vector<const FieldSpec*>>> by_section(
    const Schema& schema) {
  std::vector<std::pair<std::string, std::vector<const FieldSpec*>>> sections;
  std::map<std::string, std::size_t> index;
  index[""] = 0;
  sections.emplace_back("", std::vector<const FieldSpec*>{});
  for (const FieldSpec& field : schema.fields()) {
    const std::string section = section_of(field.path);
    const auto [where, inserted] = index.emplace(section, sections.size());
    if (inserted) sections.emplace_back(section, std::vector<const FieldSpec*>{});
    sections[where->second].second.push_back(&field);
  }
  return sections;
}

std::string markdown_cell(std::string text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|')
      escaped += "\\|";
    else if (c == '\n')
      escaped += ' ';
    else
      escaped += c;
  }
  return escaped;
}

}  // namespace

std::string kind_description(const FieldSpec& field) {
  switch (field.kind) {
    case Kind::boolean:
      return "boolean";
    case Kind::integer:
      return "integer";
    case Kind::real:
      return std::holds_alternative<std::monostate>(field.default_value) ? "real or null" : "real";
    case Kind::text:
      return "text";
    case Kind::choice: {
      std::string choices;
      for (const std::string& choice : field.choices) {
        choices += (choices.empty() ? "" : " | ") + choice;
      }
      return "one of " + choices;
    }
  }
  return "unknown";
}

std::string range_description(const FieldSpec& field) {
  if (field.min && field.max) {
    return fmt::format("{}{}, {}{}", field.min->inclusive ? '[' : '(', number(field.min->value),
                       number(field.max->value), field.max->inclusive ? ']' : ')');
  }
  if (field.min)
    return fmt::format("{} {}", field.min->inclusive ? ">=" : ">", number(field.min->value));
  if (field.max)
    return fmt::format("{} {}", field.max->inclusive ? "<=" : "<", number(field.max->value));
  return "";
}

std::string schema_reference(const Schema& schema, ReferenceFormat format,
                             const std::vector<std::string>& sections) {
  const auto all = by_section(schema);
  const auto name_of = [](const std::string& section) {
    return section.empty() ? std::string("top") : section;
  };
  for (const std::string& wanted : sections) {
    const bool known = std::any_of(all.begin(), all.end(), [&](const auto& s) {
      return !s.second.empty() && name_of(s.first) == wanted;
    });
    if (!known) {
      std::string names;
      for (const auto& s : all) {
        if (!s.second.empty()) names += (names.empty() ? "" : ", ") + name_of(s.first);
      }
      throw std::invalid_argument("no section " + wanted + " (sections: " + names + ")");
    }
  }
  std::string out;
  if (format == ReferenceFormat::markdown) {
    out +=
        "# Config reference\n\n"
        "Every key a config may set, generated from the schema by `evocpg config reference "
        "--markdown` (a test fails when this file is stale). A config is YAML: nested maps "
        "(`cpg: {tau: 1.7}`) or dotted keys; `key=value` arguments after the file override "
        "it. `parameters:` names the real keys the optimiser sets "
        "(`feedback.k1: {min: -0.005, max: 0.005, bits: 8}`), and `sweep:` lists values of "
        "keys to run one config per combination. `evocpg config check FILE` validates a config, "
        "`evocpg config show FILE` prints it with every default filled in.\n\n"
        "Keys marked *presentation* cannot change a result (where evaluations run, what is "
        "written beside them): they are left out of the config hash, so a run resumed with "
        "other ones is the same run.\n";
  }
  for (const auto& [section, fields] : all) {
    if (fields.empty()) continue;
    if (!sections.empty() &&
        std::find(sections.begin(), sections.end(), name_of(section)) == sections.end()) {
      continue;
    }
    const std::string title = section.empty() ? "Top level" : section;
    if (format == ReferenceFormat::markdown) {
      out += fmt::format(
          "\n## {}\n\n| key | type | default | range | unit | meaning |\n"
          "|---|---|---|---|---|---|\n",
          section.empty() ? title : "`" + title + "`");
      for (const FieldSpec* field : fields) {
        out += fmt::format(
            "| `{}` | {} | `{}` | {} | {} | {}{} |\n", field->path,
            markdown_cell(kind_description(*field)), markdown_cell(default_description(*field)),
            markdown_cell(range_description(*field)), field->unit,
            field->affects_results ? "" : "*presentation.* ", markdown_cell(field->doc));
      }
    } else {
      out += fmt::format("{}{}:\n", out.empty() ? "" : "\n", title);
      for (const FieldSpec* field : fields) {
        std::string facts = kind_description(*field) + ", default " + default_description(*field);
        if (const std::string range = range_description(*field); !range.empty()) {
          facts += ", " + range;
        }
        if (!field->unit.empty()) facts += ", " + field->unit;
        if (!field->affects_results) facts += ", presentation";
        out += fmt::format("  {} ({})\n      {}\n", field->path, facts, field->doc);
      }
    }
  }
  return out;
}

}  // namespace evocpg::config
