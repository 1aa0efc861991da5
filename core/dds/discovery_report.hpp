#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evocpg::dds {

// What a master knows when no worker has joined its run in evaluator.discovery_timeout.
struct DiscoveryFacts {
  int domain = 0;
  std::string dds_config;  // DdsEvaluatorOptions::dds_config
  std::filesystem::path security;
  double timeout_s = 0.0;
  std::vector<std::string> refused;  // "<worker> (<host>, pid <pid>): <why>"
  int in_pool_not_joined = 0;        // workers admitted to the pool that did not join the run
};

// The message the run fails with: the domain, the Cyclone configuration, the network
// interfaces of this host, what Cyclone warned of, the workers refused, and the commands
// that check each of them. Several lines, the first a summary.
std::string discovery_failure_message(const DiscoveryFacts& facts);

}  // namespace evocpg::dds
