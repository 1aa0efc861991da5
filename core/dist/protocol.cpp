#include "core/dist/protocol.hpp"

#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "core/dist/qos.hpp"
#include "evocpg.h"

namespace evocpg::dist {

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
    use.domain.emplace(dds_create_domain(id, dds_config.c_str()), "dds_create_domain");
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

DomainParticipant create_participant(int domain, const std::string& dds_config) {
  DomainParticipant result;
  const auto id = static_cast<dds_domainid_t>(domain);
  if (!dds_config.empty()) result.domain = std::make_unique<SharedDomain>(id, dds_config);
  result.participant = Entity(dds_create_participant(id, nullptr, nullptr),
                              "dds_create_participant (is CYCLONEDDS_URI valid?)");
  return result;
}

Topics create_topics(dds_entity_t participant) {
  return {
      Entity(dds_create_topic(participant, &evocpg_dds_WorkerState_desc, "evocpg_WorkerState",
                              nullptr, nullptr),
             "dds_create_topic WorkerState"),
      Entity(dds_create_topic(participant, &evocpg_dds_PoolAnnouncement_desc,
                              "evocpg_PoolAnnouncement", nullptr, nullptr),
             "dds_create_topic PoolAnnouncement"),
      Entity(dds_create_topic(participant, &evocpg_dds_RunAnnouncement_desc,
                              "evocpg_RunAnnouncement", nullptr, nullptr),
             "dds_create_topic RunAnnouncement"),
      Entity(dds_create_topic(participant, &evocpg_dds_Task_desc, "evocpg_Task", nullptr, nullptr),
             "dds_create_topic Task"),
      Entity(dds_create_topic(participant, &evocpg_dds_TaskStarted_desc, "evocpg_TaskStarted",
                              nullptr, nullptr),
             "dds_create_topic TaskStarted"),
      Entity(
          dds_create_topic(participant, &evocpg_dds_Result_desc, "evocpg_Result", nullptr, nullptr),
          "dds_create_topic Result"),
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

}  // namespace evocpg::dist
