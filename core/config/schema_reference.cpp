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

// The two sections of a config that are not keys of the schema: what the optimiser sets, and
// the runs of a sweep. One row a field: its name, type, default and meaning.
struct StructureField {
  const char* name;
  const char* type;
  const char* default_value;
  const char* meaning;
};

struct StructureSection {
  const char* name;
  const char* field_path;  // a field's place in a config, less the field's name
  const char* summary;
  std::vector<StructureField> fields;
};

const std::vector<StructureSection>& structure_sections() {
  static const std::vector<StructureSection> sections = {
      {"parameters",
       "parameters.KEY.",
       "A map from real-valued keys of the schema to the interval the optimiser searches, e.g. "
       "`parameters: {feedback.k1: {min: -0.005, max: 0.005, bits: 8}}`. Each entry replaces "
       "its key's value in every candidate; the key's own value is unused (`evocpg eval` and "
       "`trace` of a run directory use its best candidate's). An override sets a field of an "
       "entry: `parameters.cpg.w1.bits=12`; a new entry needs both bounds.",
       {{"min", "real", "required",
         "Lower end of the interval, included; within the key's own range."},
        {"max", "real", "required",
         "Upper end of the interval, included; above min and within the key's own range."},
        {"bits", "integer in [1, 32]", "16",
         "Binary digits of the key's code: the QEA, random search and pagmo's sga and gaco "
         "search its 2^bits values, min + code (max - min) / (2^bits - 1); NLopt and pagmo's "
         "other algorithms search the interval itself."}}},
      {"sweep",
       "sweep.",
       "Runs of one config with some keys varied, by `evocpg sweep` (one run directory a "
       "point). Each of `grid` and `zip` maps a key (any key an override may set: `gait.uz`, "
       "`seed`, `parameters.cpg.w1.bits`) to a non-empty list of single values, each validated "
       "as that key's value in the file; a key is swept once, in grid or zip.",
       {{"grid", "map of key to list", "none",
         "Every combination of the lists, the first key outermost: `grid: {gait.uz: [0, 0.2], "
         "seed: [1, 2, 3]}` is 6 runs."},
        {"zip", "map of key to list", "none",
         "Lists of one length, advancing together as one more axis, innermost: `zip: {cpg.w1: "
         "[4, 5], cpg.w2: [-3, -4]}` is 2 runs, each with the pair at its place."}}},
  };
  return sections;
}

std::string structure_reference(const StructureSection& section, ReferenceFormat format) {
  std::string out;
  if (format == ReferenceFormat::markdown) {
    out +=
        fmt::format("\n## `{}:`\n\n{}\n\n| field | type | default | meaning |\n|---|---|---|---|\n",
                    section.name, section.summary);
    for (const StructureField& field : section.fields) {
      out += fmt::format("| `{}` | {} | {} | {} |\n", field.name, field.type, field.default_value,
                         markdown_cell(field.meaning));
    }
    return out;
  }
  out += fmt::format("{}: (section)\n      {}\n", section.name, section.summary);
  for (const StructureField& field : section.fields) {
    out += fmt::format("  {}{} ({}, default {})\n      {}\n", section.field_path, field.name,
                       field.type, field.default_value, field.meaning);
  }
  return out;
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
  const auto wanted = [&sections](const std::string& name) {
    return sections.empty() || std::find(sections.begin(), sections.end(), name) != sections.end();
  };
  for (const std::string& asked : sections) {
    const bool known = std::any_of(all.begin(), all.end(),
                                   [&](const auto& s) {
                                     return !s.second.empty() && name_of(s.first) == asked;
                                   }) ||
                       std::any_of(structure_sections().begin(), structure_sections().end(),
                                   [&](const StructureSection& s) { return s.name == asked; });
    if (!known) {
      std::string names;
      for (const auto& s : all) {
        if (!s.second.empty()) names += (names.empty() ? "" : ", ") + name_of(s.first);
      }
      for (const StructureSection& s : structure_sections()) names += std::string(", ") + s.name;
      throw std::invalid_argument("no section " + asked + " (sections: " + names + ")");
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
    if (!wanted(name_of(section))) continue;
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
  for (const StructureSection& section : structure_sections()) {
    if (!wanted(section.name)) continue;
    if (format == ReferenceFormat::text && !out.empty()) out += '\n';
    out += structure_reference(section, format);
  }
  return out;
}

}  // namespace evocpg::config
