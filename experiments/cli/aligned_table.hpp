#pragma once

#include <string>
#include <vector>

namespace evocpg::cli {

// Prints rows (the first a header) on stdout, each column as wide as its widest field.
void print_aligned(const std::vector<std::vector<std::string>>& rows);

}  // namespace evocpg::cli
