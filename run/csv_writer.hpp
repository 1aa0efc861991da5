#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace evocpg {

// RFC 4180 rows: a field holding a comma, quote or line break is quoted. Numbers are written
// in their shortest form that reads back to the same double.
class CsvWriter {
 public:
  explicit CsvWriter(const std::filesystem::path& file);
  // Throws std::runtime_error when the file could not be written completely.
  void row(const std::vector<std::string>& fields);
  void close();

  static std::string number(double value);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace evocpg
