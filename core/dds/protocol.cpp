#include "core/dds/protocol.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "core/dds/cyclone_config.hpp"
#include "core/dds/qos.hpp"
#include "core/dds/security_check.hpp"
#include "core/dds/security_config.hpp"
#include "core/dds/security_error.hpp"
#include "evocpg.h"

namespace evocpg::dds {

std::string_view build_id() {
  return EVOCPG_BUILD_ID;
}

std::string discovery_partition() {
  return "evocpg";
}

std::string pool_partition(std::string_view pool_id) {
  return "evocpg/pool/" + std::string(pool_id);
}

std::string worker_partition(std::string_view pool_id, std::string_view worker_id) {
  return pool_partition(pool_id) + "/worker/" + std::string(worker_id);
}

namespace {

struct DomainUse {
  std::string config;
  std::optional<Entity> domain;
  int users = 0;
};

// Creation and deletion under one lock, so that a domain is never created while its
// previous incarnation is still being deleted.
std::mutex domains_mutex;
std::map<dds_domainid_t, DomainUse> domains;

}  // namespace

SharedDomain::SharedDomain(dds_domainid_t id, const std::string& dds_config) : id_(id) {
  const std::lock_guard lock(domains_mutex);
  DomainUse& use = domains[id];
  if (use.users == 0) {
    // Cyclone's log (through CycloneLog) has said what it refused in the configuration.
    const std::string operation =
        "dds_create_domain " + std::to_string(id) + " (Cyclone configuration: " +
        describe_cyclone_config(dds_config.substr(0, dds_config.find(",<"))) + ")";
    use.domain.emplace(dds_create_domain(id, dds_config.c_str()), operation.c_str());
    use.config = dds_config;
  } else if (use.config != dds_config) {
    throw std::runtime_error("DDS domain " + std::to_string(id) +
                             " is already in use in this process with another configuration");
  }
  ++use.users;
}

SharedDomain::~SharedDomain() {
  const std::lock_guard lock(domains_mutex);
  DomainUse& use = domains.at(id_);
  if (--use.users == 0) domains.erase(id_);
}

DomainParticipant create_participant(int domain, const std::string& dds_config,
                                     const std::optional<SecurityFiles>& security) {
  DomainParticipant result;
  const auto id = static_cast<dds_domainid_t>(domain);
  std::string config = dds_config;
  if (security) {
    check_security_files(*security, domain);
    // Cyclone reads a list of configuration sources, each overriding the ones before: the
    // network's configuration, then the security section.
    if (config.empty()) {
      const char* environment = std::getenv("CYCLONEDDS_URI");
      if (environment != nullptr) config = environment;
    }
    if (!config.empty()) config += ',';
    config += cyclone_security_config(*security);
  }
  if (!config.empty()) result.domain = std::make_unique<SharedDomain>(id, config);
  const dds_entity_t participant = dds_create_participant(id, nullptr, nullptr);
  if (participant < 0 && security) {
    throw SecurityError(security->certificate.parent_path(),
                        "DDS Security refused a participant on domain " + std::to_string(domain) +
                            " with these files (Cyclone's log above says why)");
  }
  const std::string operation = "dds_create_participant on domain " + std::to_string(domain) +
                                " (Cyclone configuration: " + describe_cyclone_config(dds_config) +
                                ")";
  result.participant = Entity(participant, operation.c_str());
  return result;
}

Topics create_topics(dds_entity_t participant) {
  const auto topic = [participant](const dds_topic_descriptor_t& type, std::string_view name) {
    const std::string text(name);
    const std::string operation = "dds_create_topic " + text;
    return Entity(dds_create_topic(participant, &type, text.c_str(), nullptr, nullptr),
                  operation.c_str());
  };
  return {
      topic(evocpg_dds_WorkerState_desc, topic_name::worker_state),
      topic(evocpg_dds_PoolAnnouncement_desc, topic_name::pool),
      topic(evocpg_dds_RunAnnouncement_desc, topic_name::announcement),
      topic(evocpg_dds_Task_desc, topic_name::task),
      topic(evocpg_dds_TaskStarted_desc, topic_name::task_started),
      topic(evocpg_dds_Result_desc, topic_name::result),
  };
}

Entity create_publisher(dds_entity_t participant, const std::string& partition) {
  Qos qos;
  qos.partition(partition);
  return Entity(dds_create_publisher(participant, qos.get(), nullptr), "dds_create_publisher");
}

Entity create_subscriber(dds_entity_t participant, const std::string& partition) {
  Qos qos;
  qos.partition(partition);
  return Entity(dds_create_subscriber(participant, qos.get(), nullptr), "dds_create_subscriber");
}

Entity create_queue_writer(dds_entity_t publisher, dds_entity_t topic) {
  Qos qos;
  qos.reliable().keep_all();
  return Entity(dds_create_writer(publisher, topic, qos.get(), nullptr), "dds_create_writer");
}

Entity create_queue_reader(dds_entity_t subscriber, dds_entity_t topic) {
  Qos qos;
  qos.reliable().keep_all();
  return Entity(dds_create_reader(subscriber, topic, qos.get(), nullptr), "dds_create_reader");
}

Entity create_state_writer(dds_entity_t publisher, dds_entity_t topic,
                           std::chrono::nanoseconds lease, bool autodispose) {
  Qos qos;
  qos.reliable().keep_last(1).transient_local();
  if (lease.count() > 0) qos.liveliness_lease(lease);
  if (!autodispose) qos.no_autodispose();
  return Entity(dds_create_writer(publisher, topic, qos.get(), nullptr), "dds_create_writer");
}

Entity create_state_reader(dds_entity_t subscriber, dds_entity_t topic) {
  // The requested liveliness stays infinite: requested must not exceed offered (RxO), and
  // each writer's own lease is what detects its death.
  Qos qos;
  qos.reliable().keep_last(1).transient_local();
  return Entity(dds_create_reader(subscriber, topic, qos.get(), nullptr), "dds_create_reader");
}

}  // namespace evocpg::dds
