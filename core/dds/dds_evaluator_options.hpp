#pragma once

#include <functional>

#include "core/dds/dds_event.hpp"
#include "core/dds/dds_pool_settings.hpp"
#include "core/eval/objective.hpp"

namespace evocpg::dds {

// A DDS evaluator's settings and what it calls back.
struct DdsEvaluatorOptions : DdsPoolSettings {
  // The run's objective, which computes in the master what no other worker can and settles a
  // disagreement of verified results. It must outlive the evaluator; without it verify must
  // be 0.
  const Objective* verifier = nullptr;
  std::function<void(const DdsEvent&)> on_event;  // called on the evaluating thread
};

}  // namespace evocpg::dds
