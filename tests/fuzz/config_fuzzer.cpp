// libFuzzer harness of the config loader: the input up to the first NUL byte is the YAML
// file, every further NUL-separated piece an override (a command-line argument cannot hold a
// NUL, so the split loses nothing an invocation could pass).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "run/evocpg_schema.hpp"

namespace {

struct Invocation {
  std::string yaml;
  std::vector<std::string> overrides;
};

Invocation split(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  Invocation invocation;
  std::size_t begin = input.find('\0');
  invocation.yaml = input.substr(0, begin);
  while (begin != std::string::npos) {
    const std::size_t end = input.find('\0', begin + 1);
    invocation.overrides.push_back(input.substr(begin + 1, end - begin - 1));
    begin = end;
  }
  return invocation;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Invocation invocation = split(data, size);
  using evocpg::config::Config;
  std::string hash;
  std::string stored;
  try {
    const Config config =
        Config::parse(invocation.yaml, "fuzz.yaml", invocation.overrides, evocpg::evocpg_schema());
    hash = config.hash();
    stored = config.to_yaml();
  } catch (const evocpg::config::ConfigError&) {
    return 0;  // bad input, reported with its place: exit status 2
  } catch (const std::exception&) {
    return 0;  // reported as an unexpected failure (exit status 1), not a crash
  }
  // A run store keeps to_yaml() and resume parses it back: it must be accepted and give the
  // same hash, or a run this config started could never be resumed.
  try {
    if (Config::parse(stored, "fuzz.yaml", {}, evocpg::evocpg_schema()).hash() == hash) return 0;
    std::cerr << "the effective config reads back with another hash:\n" << stored;
  } catch (const std::exception& e) {
    std::cerr << "the effective config does not read back: " << e.what() << '\n' << stored;
  }
  std::abort();
}
