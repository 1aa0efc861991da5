// What looking at a run costs as it grows: builds De Jong F1 runs (Han's settings, 30
// evaluations a generation) of any number of generations, and a sweep directory of many
// points, then runs `evocpg` on them and reports the store's bytes per evaluation and the wall
// time, CPU time and peak RSS of `status`, `show`, `export`, `check` and of a resume that
// computes one new generation. Reports numbers; asserts nothing.
//
//   store_scale_bench build DIR GENERATIONS [CONFIG PLANNED]
//       # a De Jong F1 run (or CONFIG's) stopped after GENERATIONS of GENERATIONS+1 (PLANNED)
//   store_scale_bench sweep DIR POINTS GENERATIONS   # POINTS finished runs and summary.csv
//   store_scale_bench measure REPEAT LABEL=EVOCPG:RUN [LABEL=EVOCPG:RUN ...]
//   store_scale_bench measure-sweep REPEAT LABEL=EVOCPG:SWEEP [...]
//
// A run is built through the run store's own writer and the real generation loop (the
// optimiser, a local evaluator on one thread), stopped by its observer after GENERATIONS, so
// it is the store `evocpg run` would leave when interrupted there and `check` and `resume`
// accept it. `measure` interleaves the labels (A B A B ...) on each command and prints each
// one's medians; a resume works on a copy of the run, so the run stays as built.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/store/store_schema.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/store/interrupted_run.hpp"

namespace {

namespace fs = std::filesystem;

const std::string dejong_f1_file = EVOCPG_SOURCE_DIR "/configs/benchmarks/dejong_f1.yaml";

evocpg::config::Config dejong_f1(int planned_generations, int seed, const std::string& file) {
  return evocpg::config::Config::load(
      file,
      {"qea.generations=" + std::to_string(planned_generations), "seed=" + std::to_string(seed)},
      evocpg::evocpg_schema());
}

// `generations` committed of `planned`: interrupted when fewer, finished when all.
void build_run(const fs::path& directory, int generations, int planned, int seed,
               const std::string& config_file = dejong_f1_file) {
  evocpg::testing::run_interrupted(directory, dejong_f1(planned, seed, config_file), generations);
}

struct Usage {
  double wall_s = 0.0;
  double cpu_s = 0.0;
  double peak_rss_mb = 0.0;
  int status = -1;
};

// Runs `arguments` with stdout and stderr to /dev/null; its wall time, CPU time (user +
// system) and peak resident set.
Usage measure_command(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);  // or the child would write what is buffered again
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) {
      ::_exit(127);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Usage usage;
  int status = 0;
  struct rusage resources {};
  if (pid < 0 || ::wait4(pid, &status, 0, &resources) != pid) return usage;
  usage.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  usage.cpu_s = seconds(resources.ru_utime) + seconds(resources.ru_stime);
  usage.peak_rss_mb = static_cast<double>(resources.ru_maxrss) / 1024.0;
  usage.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return usage;
}

void sync_file(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) throw std::runtime_error("cannot sync " + file.string());
  ::close(fd);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct Subject {
  std::string label;
  std::string evocpg;
  fs::path directory;
};

Subject parse_subject(const std::string& text) {
  const std::size_t equals = text.find('=');
  const std::size_t colon = text.find(':', equals);
  if (equals == std::string::npos || colon == std::string::npos) {
    throw std::runtime_error("expected LABEL=EVOCPG:DIRECTORY, not " + text);
  }
  return {text.substr(0, equals), text.substr(equals + 1, colon - equals - 1),
          text.substr(colon + 1)};
}

fs::path scratch(const Subject& subject, const std::string& what) {
  return subject.directory.parent_path() / (subject.directory.filename().string() + "." + what);
}

using Command = std::vector<std::string> (*)(const Subject&);

std::vector<std::string> status_of(const Subject& s) {
  return {s.evocpg, "status", "--json", s.directory.string()};
}
std::vector<std::string> show_of(const Subject& s) {
  return {s.evocpg, "show", s.directory.string()};
}
std::vector<std::string> show_json_of(const Subject& s) {
  return {s.evocpg, "show", "--json", s.directory.string()};
}
std::vector<std::string> export_of(const Subject& s) {
  return {s.evocpg, "export", s.directory.string(), "--csv", scratch(s, "csv").string()};
}
std::vector<std::string> check_of(const Subject& s) {
  return {s.evocpg, "check", s.directory.string()};
}
std::vector<std::string> resume_of(const Subject& s) {
  return {s.evocpg, "resume", scratch(s, "resumed").string(), "--jobs", "1"};
}

void print_header() {
  fmt::print("{:<10} {:<12} {:>10} {:>10} {:>10} {:>6}\n", "label", "command", "wall_s", "cpu_s",
             "rss_MB", "exit");
}

void measure(int repeat, const std::vector<Subject>& subjects,
             const std::vector<std::pair<std::string, Command>>& commands) {
  for (const Subject& s : subjects) {
    const fs::path file = evocpg::store::store_file(s.directory);
    if (fs::exists(file)) {
      fmt::print("{}: {} bytes in {}\n", s.label, fs::file_size(file), file.string());
    }
  }
  print_header();
  for (const auto& [name, command] : commands) {
    std::map<std::string, std::vector<Usage>> runs;
    for (int r = 0; r < repeat; ++r) {
      for (const Subject& s : subjects) {
        if (command == &resume_of) {
          const fs::path copy = scratch(s, "resumed");
          fs::remove_all(copy);
          fs::copy(s.directory, copy);
          // On disk before the resume starts, whose first commit would wait for the copy.
          sync_file(evocpg::store::store_file(copy));
        }
        runs[s.label].push_back(measure_command(command(s)));
        fs::remove_all(scratch(s, "csv"));
        fs::remove_all(scratch(s, "resumed"));
      }
    }
    for (const Subject& s : subjects) {
      std::vector<double> wall, cpu, rss;
      int worst = 0;
      for (const Usage& u : runs[s.label]) {
        wall.push_back(u.wall_s);
        cpu.push_back(u.cpu_s);
        rss.push_back(u.peak_rss_mb);
        worst = std::max(worst, u.status);
      }
      fmt::print("{:<10} {:<12} {:>10.4f} {:>10.4f} {:>10.1f} {:>6}\n", s.label, name, median(wall),
                 median(cpu), median(rss), worst);
    }
  }
}

int usage_error() {
  fmt::print(stderr,
             "usage: store_scale_bench build DIR GENERATIONS [CONFIG PLANNED]\n"
             "       store_scale_bench sweep DIR POINTS GENERATIONS\n"
             "       store_scale_bench measure REPEAT LABEL=EVOCPG:RUN ...\n"
             "       store_scale_bench measure-sweep REPEAT LABEL=EVOCPG:SWEEP ...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage_error();
  const std::string& mode = args[0];
  if (mode == "build" && (args.size() == 3 || args.size() == 5)) {
    const int generations = std::stoi(args[2]);
    const int planned = args.size() == 5 ? std::stoi(args[4]) : generations + 1;
    const auto start = std::chrono::steady_clock::now();
    build_run(args[1], generations, planned, 1, args.size() == 5 ? args[3] : dejong_f1_file);
    const double bytes = static_cast<double>(fs::file_size(evocpg::store::store_file(args[1])));
    fmt::print(
        "{}: {} generations, {} evaluations, {:.0f} bytes, {:.1f} bytes/evaluation, "
        "built in {:.1f} s\n",
        args[1], generations, generations * 30, bytes, bytes / (generations * 30.0),
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
  }
  if (mode == "sweep" && args.size() == 4) {
    const fs::path directory = args[1];
    const int points = std::stoi(args[2]);
    const int generations = std::stoi(args[3]);
    fs::create_directories(directory);
    std::ofstream summary(directory / "summary.csv");
    summary << "run,seed,status,generations,evaluations,best_fitness\n";
    for (int point = 1; point <= points; ++point) {
      const std::string name = fmt::format("point-{:04}", point);
      build_run(directory / name, generations, generations, point);
      summary << fmt::format("{},{},finished,{},{},\n", name, point, generations, generations * 30);
    }
    fmt::print("{}: {} points of {} generations\n", directory.string(), points, generations);
    return 0;
  }
  if ((mode == "measure" || mode == "measure-sweep") && args.size() >= 3) {
    std::vector<Subject> subjects;
    for (std::size_t i = 2; i < args.size(); ++i) subjects.push_back(parse_subject(args[i]));
    if (mode == "measure-sweep") {
      measure(std::stoi(args[1]), subjects, {{"status", &status_of}});
    } else {
      measure(std::stoi(args[1]), subjects,
              {{"status", &status_of},
               {"show", &show_of},
               {"show --json", &show_json_of},
               {"export", &export_of},
               {"check", &check_of},
               {"resume", &resume_of}});
    }
    return 0;
  }
  return usage_error();
}
