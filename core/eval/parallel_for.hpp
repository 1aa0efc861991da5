#pragma once

#include <cstddef>
#include <functional>

#include "core/eval/cancellation.hpp"

namespace evocpg {

// Runs job(0) .. job(count - 1) on up to `threads` threads, each taking the next index as soon
// as it is free. The first exception stops handing out indices and is rethrown once every
// thread has finished. When `stop` is given and is cancelled, no further index is handed out
// and the call returns normally: the caller decides what an early stop means.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
                  const Cancellation* stop = nullptr);

}  // namespace evocpg
