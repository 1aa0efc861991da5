#pragma once

#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/schema.hpp"
#include "core/dds/dds_pool_settings.hpp"

namespace evocpg {

// The evaluator.* section: where a run's candidates are evaluated, never what they evaluate
// to. Its initialisers are the keys' defaults.
struct EvaluatorSettings {
  std::string kind = "local";  // "local" or "dds"
  int jobs = 0;                // threads of the local evaluator; 0: every core
  int spawn = 0;               // local DDS workers the master starts and stops
  bool split_parts = true;     // each part of a candidate's evaluation a task of its own
  dds::DdsPoolSettings dds;
};

// The config keys of the section, each bound once to its member.
std::vector<config::FieldSpec> evaluator_keys();

// The section as `config` sets it. For evaluator.kind dds, the DDS configuration file and
// security directory are resolved against the file that named them (a file:// URI and an
// absolute directory), and refused, naming the key, when they do not exist.
EvaluatorSettings evaluator_settings(const config::Config& config);

}  // namespace evocpg
