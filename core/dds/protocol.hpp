#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/dds/duration.hpp"
#include "core/dds/entity.hpp"
#include "core/dds/security_layout.hpp"

namespace evocpg::dds {

// Bumped whenever a wire type or the meaning of a field changes; master and worker must
// agree on it exactly.
// 2: workers announce each task they start (TaskStarted) before evaluating it.
// 3: workers join a master's pool (PoolAnnouncement) once and list its runs they have joined
//    in their WorkerState; slots count over the pool's runs.
// 4: a task names the candidate's generation and the part of its evaluation it is.
inline constexpr std::uint32_t protocol_version = 4;

// Identifies the build that computes an evaluation (source revision, compiler, CPU
// architecture). A worker of another build could compute different bits, so it is refused.
std::string_view build_id();

// The topics' names; the permissions of DDS Security grant them by name
// (security_documents.hpp).
namespace topic_name {
inline constexpr std::string_view worker_state = "evocpg_WorkerState";
inline constexpr std::string_view pool = "evocpg_PoolAnnouncement";
inline constexpr std::string_view announcement = "evocpg_RunAnnouncement";
inline constexpr std::string_view task = "evocpg_Task";
inline constexpr std::string_view task_started = "evocpg_TaskStarted";
inline constexpr std::string_view result = "evocpg_Result";
}  // namespace topic_name

// Partitions carry the pool id, so masters sharing a domain stay apart: announcements are in
// one well-known partition; a pool's worker states, start notices and results in the pool's
// (they name their run); a worker's tasks in its own partition of the pool.
std::string discovery_partition();
std::string pool_partition(std::string_view pool_id);
std::string worker_partition(std::string_view pool_id, std::string_view worker_id);

// A use of a domain created with explicit Cyclone configuration. Cyclone creates a domain
// with a configuration once per process, and a process may hold several participants of it
// (the masters of tests and benchmarks, a worker beside them): they share the domain, which is
// deleted with its last user.
class SharedDomain {
 public:
  // Throws std::runtime_error when the domain is in use with another configuration.
  SharedDomain(dds_domainid_t id, const std::string& dds_config);
  ~SharedDomain();
  SharedDomain(const SharedDomain&) = delete;
  SharedDomain& operator=(const SharedDomain&) = delete;

 private:
  dds_domainid_t id_;
};

// A participant of `domain`. `dds_config` is Cyclone configuration (XML or a file:// URI);
// empty means CYCLONEDDS_URI. With `security` (the files of the participant's identity, a
// master's or a worker's) Cyclone's DDS Security is configured on top of it; the files are
// checked first, and one that cannot be used throws SecurityError naming it, as does a
// participant the security plugins refuse.
struct DomainParticipant {
  std::unique_ptr<SharedDomain> domain;  // null without explicit configuration
  Entity participant;                    // deleted before the domain
};
DomainParticipant create_participant(int domain, const std::string& dds_config,
                                     const std::optional<SecurityFiles>& security = std::nullopt);

// The topics of evocpg.idl on one participant.
struct Topics {
  Entity worker_state;
  Entity pool;
  Entity announcement;
  Entity task;
  Entity task_started;
  Entity result;
};
Topics create_topics(dds_entity_t participant);

// A publisher and a subscriber in `partition`, the QoS that keeps runs and workers apart.
Entity create_publisher(dds_entity_t participant, const std::string& partition);
Entity create_subscriber(dds_entity_t participant, const std::string& partition);
// RELIABLE + KEEP_ALL on both ends: a task or result must never be overwritten or dropped.
Entity create_queue_writer(dds_entity_t publisher, dds_entity_t topic);
Entity create_queue_reader(dds_entity_t subscriber, dds_entity_t topic);
// RELIABLE, KEEP_LAST 1, TRANSIENT_LOCAL, so a late joiner still sees the latest state.
// `lease` > 0 makes Cyclone declare the writer's instances "no writers" when it falls silent.
Entity create_state_writer(dds_entity_t publisher, dds_entity_t topic,
                           std::chrono::nanoseconds lease, bool autodispose);
Entity create_state_reader(dds_entity_t subscriber, dds_entity_t topic);

}  // namespace evocpg::dds
