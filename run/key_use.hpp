#pragma once

#include <string>
#include <vector>

#include "core/config/config.hpp"

namespace evocpg {

// A key the config sets (in its file, an override or a sweep) whose value cannot change what
// the config computes or how: nothing the config runs reads it.
struct IdleKey {
  std::string path;
  config::Location where;
  std::string why;
};

// Why nothing the config runs reads `path`, or "" when something does: its objective
// (ObjectiveType::ignores), its optimiser (the keys its optimizer.kind declares), its
// evaluator (the DDS keys under evaluator.kind: local, and the other way round) or
// `evocpg trace` (trace.duration is the free-running network's; a walk's trace is the walk).
std::string why_nothing_reads(const std::string& path, const config::Config& config);

// The keys the config sets that nothing reads, in the schema's order.
std::vector<IdleKey> idle_keys(const config::Config& config);

// The sections of the config's schema (their first part: dejong, mujoco, pagmo, ...) of which
// nothing the config runs reads a key and in which it sets none to other than its default
// and optimises none: the dejong section of a walk, mujoco of one in Bullet, whether the
// config is a file's or a run directory's (which stores every key). What `evocpg config show`
// leaves out unless asked for everything; a config read back without them is the same config.
std::vector<std::string> unread_sections(const config::Config& config);

// What a command that reads a config from its file does with these: refuses a `parameters:`
// entry that would change nothing (ConfigError at its line) and warns, at its line, of every
// other key set that changes nothing. Not for stored runs: they keep computing what they did.
void check_keys_in_use(const config::Config& config);

}  // namespace evocpg
