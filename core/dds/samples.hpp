#pragma once

#include <dds/dds.h>

#include <string>
#include <vector>

#include "core/dds/entity.hpp"
#include "core/eval/evaluator.hpp"
#include "evocpg.h"

namespace evocpg::dds {

// Takes every sample a reader holds, in batches of loaned memory, and hands each one to
// `handle(sample, info)`. Queues are always taken, never read: a read sample stays in the
// reader's history, which under KEEP_ALL grows without bound. The loan is returned even when
// `handle` throws.
template <class Sample, class Handler>
void take_all(dds_entity_t reader, Handler&& handle) {
  constexpr int batch = 64;
  for (;;) {
    void* samples[batch] = {};
    dds_sample_info_t infos[batch];
    const dds_return_t count = check(dds_take(reader, samples, infos, batch, batch), "dds_take");
    if (count == 0) return;
    struct Loan {
      dds_entity_t reader;
      void** samples;
      dds_return_t count;
      ~Loan() { dds_return_loan(reader, samples, count); }
    } loan{reader, samples, count};
    for (dds_return_t i = 0; i < count; ++i) {
      handle(*static_cast<const Sample*>(samples[i]), infos[i]);
    }
    if (count < batch) return;
  }
}

// A Result sample borrows the strings and vectors of this object, so it must outlive the
// dds_write that sends it.
class ResultMessage {
 public:
  ResultMessage(std::string worker_id, std::string run_id, std::uint64_t task_id,
                std::uint32_t attempt, const TaskResult& result);
  const evocpg_dds_Result& sample() const { return sample_; }

 private:
  std::string worker_id_;
  std::string run_id_;
  std::string status_;
  std::string reason_;
  std::vector<std::string> metric_names_;
  std::vector<evocpg_dds_Metric> metrics_;
  evocpg_dds_Result sample_{};
};

// The TaskResult a Result sample describes; throws std::invalid_argument for a status name
// this build does not know.
TaskResult to_task_result(const evocpg_dds_Result& sample);

// The evaluator's view of a Task sample.
Task to_task(const evocpg_dds_Task& sample);

}  // namespace evocpg::dds
