#include "qea/qea_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace evocpg::qea {

namespace {

void require_at_least_one(int value, const char* field) {
  if (value < 1) {
    throw std::invalid_argument(std::string("QeaSettings.") + field + " must be >= 1, got " +
                                std::to_string(value));
  }
}

}  // namespace

void QeaSettings::validate() const {
  require_at_least_one(population, "population");
  require_at_least_one(observations, "observations");
  require_at_least_one(local_group_size, "local_group_size");
  require_at_least_one(local_period, "local_period");
  require_at_least_one(global_period, "global_period");
  if (max_generations < 0) {
    throw std::invalid_argument("QeaSettings.max_generations must be >= 0, got " +
                                std::to_string(max_generations));
  }
  for (std::size_t entry = 0; entry < rotation_table.size(); ++entry) {
    if (!std::isfinite(rotation_table[entry])) {
      throw std::invalid_argument("QeaSettings.rotation_table[" + std::to_string(entry) +
                                  "] is not finite");
    }
  }
  if (!(gamma >= 0.0 && gamma <= 1.0)) {
    throw std::invalid_argument("QeaSettings.gamma must be in [0, 1], got " +
                                std::to_string(gamma));
  }
  if (!(h_epsilon >= 0.0 && h_epsilon < 0.5)) {
    throw std::invalid_argument("QeaSettings.h_epsilon must be in [0, 0.5), got " +
                                std::to_string(h_epsilon));
  }
}

}  // namespace evocpg::qea
