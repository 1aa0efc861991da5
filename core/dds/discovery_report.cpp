#include "core/dds/discovery_report.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <cstdlib>

#include "core/dds/cyclone_config.hpp"
#include "core/dds/cyclone_log.hpp"

namespace evocpg::dds {

namespace {

// The IPv4 interfaces up on this host, each with what Cyclone needs of it: workers on other
// hosts are found by multicast unless the configuration lists peers.
std::string host_interfaces() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "unknown (getifaddrs failed)";
  std::string described;
  for (const ifaddrs* each = list; each != nullptr; each = each->ifa_next) {
    if (each->ifa_addr == nullptr || each->ifa_addr->sa_family != AF_INET) continue;
    if ((each->ifa_flags & IFF_UP) == 0) continue;
    char address[INET_ADDRSTRLEN] = {};
    const auto* ipv4 = reinterpret_cast<const sockaddr_in*>(each->ifa_addr);
    inet_ntop(AF_INET, &ipv4->sin_addr, address, sizeof address);
    std::string flags;
    if ((each->ifa_flags & IFF_LOOPBACK) != 0) flags = "loopback, ";
    flags += (each->ifa_flags & IFF_MULTICAST) != 0 ? "multicast" : "no multicast";
    described +=
        fmt::format("{}{} {} ({})", described.empty() ? "" : ", ", each->ifa_name, address, flags);
  }
  freeifaddrs(list);
  return described.empty() ? "none with IPv4" : described;
}

// The same configuration for a command run by hand: the file, or CYCLONEDDS_URI as set here.
std::string configuration_prefix(const std::string& dds_config) {
  constexpr std::string_view file_scheme = "file://";
  if (dds_config.starts_with(file_scheme)) return "CYCLONEDDS_URI=" + dds_config + " ";
  const char* environment = std::getenv("CYCLONEDDS_URI");
  if (dds_config.empty() && environment != nullptr && *environment != '\0') {
    return fmt::format("CYCLONEDDS_URI='{}' ", environment);
  }
  return "";
}

}  // namespace

std::string discovery_failure_message(const DiscoveryFacts& facts) {
  std::string message = fmt::format(
      "no DDS worker joined the run within {} s (evaluator.discovery_timeout) on DDS domain {}",
      facts.timeout_s, facts.domain);
  message +=
      fmt::format("\n  Cyclone configuration: {}", describe_cyclone_config(facts.dds_config));
  if (!facts.security.empty()) {
    message += fmt::format("\n  DDS Security: {} (workers need an identity of its CA)",
                           facts.security.string());
  }
  message += fmt::format("\n  network interfaces of this host: {}", host_interfaces());
  for (const std::string& warning : recent_cyclone_warnings()) {
    message += fmt::format("\n  Cyclone DDS warned: {}", warning);
  }
  for (const std::string& refused : facts.refused) {
    message += fmt::format("\n  refused worker {}", refused);
  }
  if (facts.in_pool_not_joined > 0) {
    message += fmt::format(
        "\n  {} worker(s) heard did not join this run (their log says why: \"refusing run\")",
        facts.in_pool_not_joined);
  }
  const std::string prefix = configuration_prefix(facts.dds_config);
  std::string worker = fmt::format("evocpg worker --domain {}", facts.domain);
  if (facts.dds_config.starts_with("file://")) {
    worker += " --dds-config " + facts.dds_config.substr(7);
  }
  if (!facts.security.empty()) worker += " --security DIR";
  message += fmt::format(
      "\n  check: is `{}` running on a host that reaches this one? Do the hosts hear each other: "
      "`{}ddsperf -i {} -D 20 pong` on a worker's host, then `{}ddsperf -i {} -D 10 ping` here "
      "(it lists each participant it hears, and the round trips)",
      worker, prefix, facts.domain, prefix, facts.domain);
  message +=
      "\n  the generations stored are kept: `evocpg resume RUN_DIRECTORY` continues the run; "
      "evaluator.discovery_timeout=0 waits for workers for ever";
  return message;
}

}  // namespace evocpg::dds
