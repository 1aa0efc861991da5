#include "run/evaluator_settings.hpp"

#include <filesystem>
#include <string>
#include <string_view>

#include "core/config/config_error.hpp"
#include "core/config/section_table.hpp"
#include "core/dds/cyclone_config.hpp"

namespace evocpg {

namespace {

using Table = config::SectionTable<EvaluatorSettings>;

// Where candidates are evaluated, and how a DDS master finds its workers.
void declare_placement(Table& t) {
  using namespace config::declare;
  t.choice(
       "evaluator.kind", [](auto& s) -> auto& { return s.kind; }, {"local", "dds"},
       "Where candidates are evaluated: this process, or `evocpg worker` processes over "
       "Cyclone DDS.")
      .presentation()
      .integer(
          "evaluator.jobs", [](auto& s) -> auto& { return s.jobs; }, at_least(0), at_most(1024),
          "Worker threads of the local evaluator; 0 means every core.")
      .presentation()
      .integer(
          "evaluator.domain", [](auto& s) -> auto& { return s.dds.domain; }, at_least(0),
          at_most(230), "DDS domain id of the master and its workers.")
      .presentation()
      .text(
          "evaluator.dds_config", [](auto& s) -> auto& { return s.dds.dds_config; },
          "Cyclone DDS XML configuration file, used instead of CYCLONEDDS_URI (as a "
          "worker's --dds-config is); empty: CYCLONEDDS_URI.")
      .presentation()
      .decoded_elsewhere()
      .declared(presentation(
          text("evaluator.security", "",
               "Security directory made by `evocpg security init`: DDS Security with its master "
               "identity (only workers of its CA join; every topic encrypted) and, for "
               "evaluator.spawn, its worker identity. Empty: none.")))
      .integer(
          "evaluator.min_workers", [](auto& s) -> auto& { return s.dds.min_workers; }, at_least(1),
          at_most(10000), "DDS workers to wait for before the first generation.")
      .presentation()
      .real(
          "evaluator.discovery_timeout", [](auto& s) -> auto& { return s.dds.discovery_timeout_s; },
          at_least(0), at_most(kOneDay), "s",
          "A DDS run whose first generation finds no worker in this time fails, naming its "
          "domain, Cyclone configuration and what to check (the run is kept for evocpg "
          "resume); 0 waits for ever.")
      .presentation()
      .integer(
          "evaluator.spawn", [](auto& s) -> auto& { return s.spawn; }, at_least(0), at_most(256),
          "Local `evocpg worker` processes the master starts and stops.")
      .presentation();
}

// How the master supervises DDS workers (the failure policy), hands out an evaluation's parts
// and checks results.
void declare_failure_policy(Table& t) {
  using namespace config::declare;
  t.real(
       "evaluator.lease", [](auto& s) -> auto& { return s.dds.lease_s; }, above(0), at_most(3600),
       "s", "Liveliness lease of DDS workers: a silent worker's tasks are re-queued after it.")
      .presentation()
      .integer(
          "evaluator.max_attempts", [](auto& s) -> auto& { return s.dds.max_attempts; },
          at_least(1), at_most(1000),
          "Distinct DDS workers that had started a task it may be lost on before it is "
          "FAILED.")
      .presentation()
      .real(
          "evaluator.timeout_factor", [](auto& s) -> auto& { return s.dds.timeout_factor; },
          at_least(1), at_most(1000), "",
          "A DDS worker is hung after this many times the longest evaluation without a "
          "result.")
      .presentation()
      .real(
          "evaluator.timeout_min", [](auto& s) -> auto& { return s.dds.timeout_min_s; }, above(0),
          at_most(kOneDay), "s", "Lower bound of the hung-worker timeout.")
      .presentation()
      .real(
          "evaluator.initial_timeout", [](auto& s) -> auto& { return s.dds.initial_timeout_s; },
          above(0), at_most(kOneDay), "s",
          "Hung-worker timeout before any evaluation time has been observed.")
      .presentation()
      .boolean(
          "evaluator.backups", [](auto& s) -> auto& { return s.dds.backups; },
          "Once a generation has nothing queued, idle DDS workers get second copies of "
          "tasks that would finish sooner there (each worker's speed is its recent "
          "median evaluation) or have stalled; the first result wins.")
      .presentation()
      .real(
          "evaluator.backup_after", [](auto& s) -> auto& { return s.dds.backup_after; },
          at_least(1), at_most(1000), "",
          "A task has stalled once it has run this many times the median evaluation of its "
          "generation so far, and two leases.")
      .presentation()
      .boolean(
          "evaluator.split_parts", [](auto& s) -> auto& { return s.split_parts; },
          "Hand out each part of a candidate's evaluation (its walk in each disturbance "
          "scenario, scenarios.count) as a task of its own, and combine them in the "
          "master; false evaluates a candidate's parts one after another in one task. "
          "Either gives the same bits.")
      .presentation()
      .real(
          "evaluator.verify", [](auto& s) -> auto& { return s.dds.verify; }, at_least(0),
          at_most(1), "",
          "Fraction of DDS results computed a second time, on another worker (in the master "
          "when there is none), chosen from (seed, generation, candidate); a worker whose "
          "result the master contradicts is quarantined for the run and its results of the "
          "generation computed again.")
      .presentation();
}

const Table& evaluator_table() {
  static const Table table = [] {
    Table t;
    declare_placement(t);
    declare_failure_policy(t);
    return t;
  }();
  return table;
}

// A directory held by `key`, relative to the config file that set it (as existing_file
// resolves a file).
std::filesystem::path existing_directory(const config::Config& config, std::string_view key) {
  const std::filesystem::path given = config.text(key);
  const config::Location& at = config.where(key);
  const bool from_file = at.source != "command line" && at.source != "default";
  const std::filesystem::path resolved =
      given.is_relative() && from_file ? std::filesystem::path(at.source).parent_path() / given
                                       : given;
  if (!std::filesystem::is_directory(resolved)) {
    throw config::ConfigError(at, std::string(key), "directory not found: " + resolved.string());
  }
  return std::filesystem::absolute(resolved);
}

}  // namespace

std::vector<config::FieldSpec> evaluator_keys() {
  return evaluator_table().keys();
}

EvaluatorSettings evaluator_settings(const config::Config& config) {
  EvaluatorSettings settings = evaluator_table().decode(config);
  if (settings.kind != "dds") return settings;  // a local run reads neither file
  if (!config.text("evaluator.dds_config").empty()) {
    settings.dds.dds_config =
        dds::cyclone_config_of_file(config.existing_file("evaluator.dds_config"));
  }
  if (!config.text("evaluator.security").empty()) {
    settings.dds.security = existing_directory(config, "evaluator.security");
  }
  return settings;
}

}  // namespace evocpg
