#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/optimize/optimizer.hpp"

namespace evocpg::testing {

// An optimiser whose batches are fixed in advance: generation g asks `batch_size` candidates
// with values {g, i} (i the candidate's index), remembers every fitness it is told, and is done
// after `generations` tells. The smallest optimiser that shows what a loop asked and told.
class ScriptedOptimizer final : public Optimizer {
 public:
  ScriptedOptimizer(int generations, std::size_t batch_size)
      : generations_(generations), batch_size_(batch_size) {}

  int generation() const override { return static_cast<int>(told_.size()); }
  const std::vector<Candidate>& ask() override {
    ++asks_;
    batch_.clear();
    for (std::size_t i = 0; i < batch_size_; ++i) {
      batch_.push_back({i, {}, {static_cast<double>(generation()), static_cast<double>(i)}});
    }
    return batch_;
  }
  void tell(const std::vector<double>& fitness) override { told_.push_back(fitness); }

  bool done() const override { return generation() >= generations_; }
  std::string termination_reason() const override { return done() ? "scripted end" : ""; }
  bool has_best() const override { return !told_.empty(); }
  Solution best() const override { return {{}, {}, told_.empty() ? 0.0 : told_.back().front()}; }

  nlohmann::json save() const override { return {{"told", told_}}; }
  void load(const nlohmann::json& state) override {
    told_ = state.at("told").get<std::vector<std::vector<double>>>();
  }

  // Every batch's fitnesses, in the order they were told.
  const std::vector<std::vector<double>>& told() const { return told_; }
  int asks() const { return asks_; }

 private:
  int generations_;
  std::size_t batch_size_;
  std::vector<Candidate> batch_;
  std::vector<std::vector<double>> told_;
  int asks_ = 0;
};

}  // namespace evocpg::testing
