#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/key_declarations.hpp"

// One declaration per setting: a section of the config is a struct, and a SectionTable binds
// each of its members to one key, with the key's bounds, unit and doc. The table generates the
// schema's entries, decodes a config into the struct and gives the `parameters:` setters of
// its real keys, so a setting is written once. The struct's initialisers are the defaults;
// where a key's default differs on purpose from the struct's, its declaration says so
// (`config_default`).
namespace evocpg::config {

template <class Section>
class SectionTable {
 public:
  // Where a key's value goes in the section: a capture-less lambda `[](auto& s) -> auto& {
  // return s.member; }`, so that a nested member or an array element is bound as plainly as a
  // direct one.
  template <class T>
  using Member = T& (*)(Section&);
  // Writes an optimised value into the section: what a `parameters:` key becomes.
  using Setter = std::function<void(Section&, double)>;

  SectionTable& real(std::string path, Member<double> member, std::optional<Bound> lo,
                     std::optional<Bound> hi, std::string unit, std::string doc) {
    add(declare::real(std::move(path), member(defaults_), lo, hi, std::move(unit), std::move(doc)),
        [member](const Config& c, const std::string& p, Section& s) { member(s) = c.real(p); });
    entries_.back().set = [member](Section& s, double value) { member(s) = value; };
    return *this;
  }
  // A real key that may be null (std::nullopt), its default.
  SectionTable& nullable_real(std::string path, Member<std::optional<double>> member,
                              std::optional<Bound> lo, std::optional<Bound> hi, std::string unit,
                              std::string doc) {
    if (member(defaults_)) throw std::logic_error(path + ": a nullable key defaults to null");
    add(declare::nullable_real(std::move(path), lo, hi, std::move(unit), std::move(doc)),
        [member](const Config& c, const std::string& p, Section& s) {
          member(s) = c.optional_real(p);
        });
    entries_.back().set = [member](Section& s, double value) { member(s) = value; };
    return *this;
  }
  template <class Int = int>
  SectionTable& integer(std::string path, std::type_identity_t<Member<Int>> member,
                        std::optional<Bound> lo, std::optional<Bound> hi, std::string doc) {
    add(declare::integer(std::move(path), static_cast<std::int64_t>(member(defaults_)), lo, hi,
                         std::move(doc)),
        [member](const Config& c, const std::string& p, Section& s) {
          member(s) = static_cast<Int>(c.integer(p));
        });
    return *this;
  }
  SectionTable& boolean(std::string path, Member<bool> member, std::string doc) {
    add(declare::boolean(std::move(path), member(defaults_), std::move(doc)),
        [member](const Config& c, const std::string& p, Section& s) { member(s) = c.boolean(p); });
    return *this;
  }
  SectionTable& text(std::string path, Member<std::string> member, std::string doc) {
    add(declare::text(std::move(path), member(defaults_), std::move(doc)),
        [member](const Config& c, const std::string& p, Section& s) { member(s) = c.text(p); });
    return *this;
  }
  // A choice held as its name.
  SectionTable& choice(std::string path, Member<std::string> member,
                       std::vector<std::string> choices, std::string doc) {
    add(declare::choice(std::move(path), member(defaults_), std::move(choices), std::move(doc)),
        [member](const Config& c, const std::string& p, Section& s) { member(s) = c.text(p); });
    return *this;
  }
  // A choice held as an enum (or any value type): each name with its value, in the order the
  // reference lists them (`choice<Engine>(...)`).
  template <class Enum>
  SectionTable& choice(std::string path, std::type_identity_t<Member<Enum>> member,
                       std::vector<std::pair<std::string, Enum>> names, std::string doc) {
    std::vector<std::string> choices;
    std::optional<std::string> default_name;
    for (const auto& [name, value] : names) {
      choices.push_back(name);
      if (value == member(defaults_)) default_name = name;
    }
    if (!default_name) throw std::logic_error(path + ": the struct's default has no name");
    add(declare::choice(std::move(path), *default_name, std::move(choices), std::move(doc)),
        [member, names = std::move(names)](const Config& c, const std::string& p, Section& s) {
          const std::string& chosen = c.text(p);
          for (const auto& [name, value] : names) {
            if (name == chosen) member(s) = value;
          }
        });
    return *this;
  }

  // Of the key declared last: it cannot change any result (declare::presentation).
  SectionTable& presentation() {
    last().field = declare::presentation(std::move(last().field));
    return *this;
  }
  // Of the key declared last: added after runs were stored (declare::added_later).
  SectionTable& added_later() {
    last().field = declare::added_later(std::move(last().field));
    return *this;
  }
  // Of the key declared last: its default in a config is `value`, not the struct's, for the
  // reason `why` gives (kept here, beside the exception, for a reader of the table).
  SectionTable& config_default(Value value, std::string_view why) {
    if (why.empty()) throw std::logic_error(last().field.path + ": say why the defaults differ");
    if (value.index() != last().field.default_value.index()) {
      throw std::logic_error(last().field.path + ": a config default of another type");
    }
    last().field.default_value = std::move(value);
    return *this;
  }
  // A key of the section that no member holds (one several sections share, or one whose value
  // needs the rest of the config): declared in its place, decoded by the section's own code.
  SectionTable& declared(FieldSpec field) {
    add(std::move(field), nullptr);
    return *this;
  }
  // Of the key declared last: declared here but decoded by the section's own code (a path
  // resolved against its file, a value that needs the rest of the config).
  SectionTable& decoded_elsewhere() {
    last().read = nullptr;
    return *this;
  }

  std::vector<FieldSpec> keys() const {
    std::vector<FieldSpec> keys;
    keys.reserve(entries_.size());
    for (const Entry& entry : entries_) keys.push_back(entry.field);
    return keys;
  }
  // The section as `config` sets it, starting from `start` (the struct's defaults unless a
  // caller has filled what the table does not decode).
  Section decode(const Config& config, Section start = Section{}) const {
    for (const Entry& entry : entries_) {
      if (entry.read) entry.read(config, entry.field.path, start);
    }
    return start;
  }
  // The setter of a real key (nullable or not), for `parameters:`; empty for a key that is not
  // a real key of this section.
  Setter setter(std::string_view path) const {
    for (const Entry& entry : entries_) {
      if (entry.set && entry.field.path == path) return entry.set;
    }
    return {};
  }

 private:
  using Reader = std::function<void(const Config&, const std::string&, Section&)>;
  struct Entry {
    FieldSpec field;
    Reader read;
    Setter set;
  };

  void add(FieldSpec field, Reader read) {
    entries_.push_back({std::move(field), std::move(read), {}});
  }
  Entry& last() {
    if (entries_.empty()) throw std::logic_error("a modifier before any key");
    return entries_.back();
  }

  Section defaults_{};
  std::vector<Entry> entries_;
};

}  // namespace evocpg::config
