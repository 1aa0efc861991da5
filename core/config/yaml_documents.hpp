#pragma once

#include <yaml-cpp/mark.h>

#include <optional>
#include <string>

namespace evocpg::config {

// Where a second YAML document begins in `text` (after a "---" or "..." line), if it has one;
// `text` is one whose first document parses. yaml-cpp's Load reads the first document and
// says nothing of the rest, so a config split in two would silently lose its second half.
// Reads at most two documents: on some malformed inputs yaml-cpp's parser yields empty
// documents without end, so reading "all of them" (YAML::LoadAll) never returns.
std::optional<YAML::Mark> second_document_start(const std::string& text);

}  // namespace evocpg::config
