#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/core/store/command.hpp"

namespace evocpg::testing {

// A command line of words, each quoted for the shell.
inline std::string shell_words(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& word : words) {
    std::string quoted = "'";
    for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (line.empty() ? "" : " ") + quoted + "'";
  }
  return line;
}

// What a program printed: its exit status (-1 when it did not exit), stdout and stderr.
struct Output {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs `words` to completion, its stdout and stderr kept in files of `scratch`.
inline Output run_program(const std::vector<std::string>& words,
                          const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "program.out";
  const std::filesystem::path err = scratch / "program.err";
  const std::string line =
      shell_words(words) + " >" + shell_words({out.string()}) + " 2>" + shell_words({err.string()});
  const int status = std::system(line.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

// `evocpg ARGS`' stdout parsed as JSON (`show --json`), failing the test when it exits non-zero.
inline nlohmann::json evocpg_json(const std::vector<std::string>& arguments,
                                  const std::filesystem::path& scratch) {
  std::vector<std::string> words{evocpg_executable().string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  const Output output = run_program(words, scratch);
  EXPECT_EQ(output.status, 0) << output.err;
  return nlohmann::json::parse(output.out);
}

}  // namespace evocpg::testing
