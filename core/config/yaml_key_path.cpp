#include "core/config/yaml_key_path.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <vector>

namespace evocpg::config {

namespace {

// Follows yaml-cpp's parse events and keeps the keys of the mappings the parser is inside.
class KeyPathTracker final : public YAML::EventHandler {
 public:
  // Between two entries (the innermost mapping expects a key) the error follows the last
  // entry read, so that key is named.
  std::string path() const {
    std::string out;
    for (const Frame& frame : frames_) {
      if (!frame.is_map || frame.key.empty()) continue;
      out += (out.empty() ? "" : ".") + frame.key;
    }
    return out;
  }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { on_leaf(""); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { on_leaf(""); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    on_leaf(value);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool is_map = false;
    bool expecting_key = true;
    std::string key;
  };

  void on_leaf(const std::string& value) {
    if (frames_.empty() || !frames_.back().is_map) return;
    Frame& map = frames_.back();
    if (map.expecting_key) map.key = value;
    map.expecting_key = !map.expecting_key;
  }

  void open(bool is_map) {
    // A collection as a mapping's key has no name; its content is still inside the map.
    if (!frames_.empty() && frames_.back().is_map && frames_.back().expecting_key) {
      frames_.back().key.clear();
    }
    frames_.push_back({is_map, true, {}});
  }

  void close() {
    if (!frames_.empty()) frames_.pop_back();
    if (frames_.empty() || !frames_.back().is_map) return;
    Frame& map = frames_.back();
    // A collection that was a key leaves the key unnamed; one that was a value ends its entry.
    if (map.expecting_key) map.key.clear();
    map.expecting_key = !map.expecting_key;
  }

  std::vector<Frame> frames_;
};

}  // namespace

std::string key_path_at_syntax_error(const std::string& text) {
  std::istringstream in(text);
  KeyPathTracker tracker;
  try {
    // The first document only: it is the one YAML::Load read (and found the error in).
    YAML::Parser parser(in);
    parser.HandleNextDocument(tracker);
  } catch (const YAML::Exception&) {
    return tracker.path();
  }
  return "";
}

}  // namespace evocpg::config
