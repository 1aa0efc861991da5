// libFuzzer harness of the URDF loader (urdfdom, then the checks the walk relies on).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "sim/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const evocpg::sim::RobotModel model = evocpg::sim::RobotModel::from_string(
        std::string(reinterpret_cast<const char*>(data), size));
    // What the rollout reads first from an accepted model.
    std::vector<double> zero(static_cast<std::size_t>(model.joint_count()), 0.0);
    const auto poses = evocpg::sim::link_poses(model, zero);
    evocpg::sim::collision_vertical_extent(model, poses);
  } catch (const std::exception&) {
    // Rejected with a message naming the element: not a crash.
  }
  return 0;
}
