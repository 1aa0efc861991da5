#pragma once

namespace evocpg::testing {

// The first value of a candidate that dds_crashing_worker dies on.
inline constexpr double crash_marker = 0.123456789;

}  // namespace evocpg::testing
