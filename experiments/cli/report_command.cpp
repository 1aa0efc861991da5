// `evocpg report DIR`: one self-contained HTML page of a run, a sweep or an experiment. This
// command gathers the numbers and tables (as export and trace do); scripts/report.py draws the
// figures with matplotlib and writes the page.
#include <fmt/format.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/data/data_directory.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/report_data.hpp"
#include "experiments/script_process.hpp"
#include "run/stop_signal.hpp"

namespace evocpg::cli {

namespace fs = std::filesystem;

namespace {

// The temporary directory, or /tmp when TMPDIR names none (as Python's tempfile falls back):
// a report needs a few scratch files, not that variable.
fs::path temporary_directory() {
  std::error_code error;
  fs::path directory = fs::temp_directory_path(error);
  return error ? fs::path("/tmp") : directory;
}

// A directory of the report's own under the temporary directory, removed with this.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern = (temporary_directory() / "evocpg-report-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary directory like " + pattern);
    }
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The page of one look: the data as JSON beside the other scratch files, drawn and written
// by scripts/report.py (which replaces `out` whole, so a page reloading meanwhile never
// reads half of one).
void write_page(const nlohmann::json& data, const fs::path& scratch, const fs::path& out) {
  const fs::path data_file = scratch / "report.json";
  std::ofstream(data_file) << data.dump(1) << '\n';
  const fs::path script = data_directory() / "scripts/report.py";
  if (const std::optional<std::string> failure =
          run_script(script, {data_file.string(), out.string()})) {
    throw std::runtime_error(fmt::format("{} failed ({}), so {} was not written", script.string(),
                                         *failure, out.string()));
  }
}

}  // namespace

void add_report(CLI::App& app, ReportArgs& args) {
  CLI::App* command = app.add_subcommand(
      "report",
      "Write one self-contained HTML page of a run, sweep or experiment directory: its "
      "numbers and matplotlib figures, readable offline");
  command->add_option("directory", args.directory, "Run, sweep or experiment directory")
      ->required();
  command->add_option("--out", args.out, "The HTML file (default: DIR/report.html)");
  command->add_flag("--watch", args.watch,
                    "Rewrite the page every --interval seconds until nothing runs there or "
                    "Ctrl-C; meanwhile the page reloads itself");
  command->add_option("--interval", args.interval_s, "Seconds between rewrites of --watch")
      ->check(CLI::Range(0.05, 3600.0));
}

int report_command(const ReportArgs& args) {
  const fs::path directory = args.directory;
  const ReportedDirectory kind = reported_directory(directory);
  const fs::path out = args.out.empty() ? directory / "report.html" : fs::path(args.out);
  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    throw UsageError(
        fmt::format("cannot write {}: {} is not a directory", out.string(), folder.string()));
  }
  // The page is written beside itself first and renamed, so the folder must be writable.
  if (::access(folder.c_str(), W_OK) != 0) {
    throw UsageError(
        fmt::format("cannot write {}: {} is not writable ({}); --out FILE writes "
                    "the page elsewhere",
                    out.string(), folder.string(), std::strerror(errno)));
  }
  if (args.watch) install_stop_handlers();
  const ScratchDirectory scratch;
  ReportGatherer gatherer(directory, kind, scratch.path());
  // A browser's reload counts whole seconds.
  const int refresh_s = std::max(1, static_cast<int>(std::ceil(args.interval_s)));
  for (;;) {
    ReportData look = gatherer.look();
    const bool again = args.watch && look.running && !stop_requested.cancelled();
    look.json["refresh_s"] = again ? nlohmann::json(refresh_s) : nlohmann::json(nullptr);
    write_page(look.json, scratch.path(), out);
    if (args.watch) {
      fmt::print("{}: {} ({})\n", out.string(), look.json.value("state", ""),
                 again ? "reloading itself" : "final");
      std::fflush(stdout);
    }
    if (!again) break;
    if (!wait_unless_stopped(args.interval_s)) {
      // Watching ends here: the last page stops reloading itself.
      look.json["refresh_s"] = nullptr;
      write_page(look.json, scratch.path(), out);
      break;
    }
  }
  if (!args.watch) {
    fmt::print("{}\n", out.string());
  } else if (stop_requested.cancelled()) {
    fmt::print("{}: stopped watching\n", out.string());
  }
  return 0;
}

}  // namespace evocpg::cli
