#include "run/csv_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace evocpg {

namespace {

std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) out_ << (i ? "," : "") << quoted(fields[i]);
  out_ << '\n';
}

void CsvWriter::close() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + file_.string());
}

std::string CsvWriter::number(double value) {
  return fmt::format("{}", value);
}

}  // namespace evocpg
