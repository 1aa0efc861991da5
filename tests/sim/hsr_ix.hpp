#pragma once

#include <filesystem>
#include <memory>

#include "sim/robot_model.hpp"

namespace evocpg::sim {

// The built-in HSR-IX, parsed once and shared by every test of the process.
inline std::shared_ptr<const RobotModel> hsr_ix() {
  static const auto model = std::make_shared<const RobotModel>(
      RobotModel::from_file(std::filesystem::path(EVOCPG_SOURCE_DIR) / "sim/models/hsr_ix.urdf"));
  return model;
}

}  // namespace evocpg::sim
