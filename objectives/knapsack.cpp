#include "objectives/knapsack.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "core/eval/random.hpp"

namespace evocpg {

namespace {

std::runtime_error parse_error(const std::filesystem::path& path, int line,
                               const std::string& what) {
  return std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

// Parses one number at the front of `text` and consumes it with its trailing blanks.
std::optional<double> take_number(std::string_view& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || !std::isfinite(value)) return std::nullopt;
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  text = trim(text);
  return value;
}

void require_matching_size(const KnapsackInstance& instance,
                           const std::vector<std::uint8_t>& selected) {
  if (selected.size() != instance.size()) {
    throw std::invalid_argument("knapsack: selection has " + std::to_string(selected.size()) +
                                " bits for " + std::to_string(instance.size()) + " items");
  }
}

}  // namespace

KnapsackInstance load_knapsack(const std::filesystem::path& path, std::optional<double> capacity) {
  std::ifstream in(path);
  if (!in) throw parse_error(path, 0, "cannot open knapsack file");
  KnapsackInstance instance;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view content(line);
    if (const auto comment = content.find('#'); comment != std::string_view::npos) {
      content = content.substr(0, comment);
    }
    content = trim(content);
    if (content.empty()) continue;
    const std::optional<double> weight = take_number(content);
    const std::optional<double> profit = weight ? take_number(content) : std::nullopt;
    if (!weight || !profit || !content.empty()) {
      throw parse_error(
          path, line_number,
          "expected two numbers 'weight profit', got '" + std::string(trim(line)) + "'");
    }
    if (*weight <= 0.0) {
      throw parse_error(path, line_number,
                        "weight must be positive, got " + std::to_string(*weight));
    }
    if (*profit < 0.0) {
      throw parse_error(path, line_number,
                        "profit must not be negative, got " + std::to_string(*profit));
    }
    instance.weights.push_back(*weight);
    instance.profits.push_back(*profit);
  }
  if (instance.weights.empty()) throw parse_error(path, line_number, "no items");
  if (capacity) {
    if (!(*capacity > 0.0) || !std::isfinite(*capacity)) {
      throw std::invalid_argument("knapsack capacity must be positive and finite, got " +
                                  std::to_string(*capacity));
    }
    instance.capacity = *capacity;
  } else {
    instance.capacity = 0.5 * total_weight(instance, std::vector<std::uint8_t>(instance.size(), 1));
  }
  return instance;
}

KnapsackInstance generate_knapsack(std::size_t items, std::uint64_t seed) {
  Rng rng(seed);
  KnapsackInstance instance;
  instance.weights.reserve(items);
  instance.profits.reserve(items);
  for (std::size_t i = 0; i < items; ++i) {
    const double weight = rng.uniform(1.0, 10.0);
    instance.weights.push_back(weight);
    instance.profits.push_back(weight + 5.0);
  }
  instance.capacity = 0.5 * total_weight(instance, std::vector<std::uint8_t>(items, 1));
  return instance;
}

double total_weight(const KnapsackInstance& instance, const std::vector<std::uint8_t>& selected) {
  require_matching_size(instance, selected);
  double weight = 0.0;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    if (selected[i]) weight += instance.weights[i];
  }
  return weight;
}

double total_profit(const KnapsackInstance& instance, const std::vector<std::uint8_t>& selected) {
  require_matching_size(instance, selected);
  double profit = 0.0;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    if (selected[i]) profit += instance.profits[i];
  }
  return profit;
}

bool is_feasible(const KnapsackInstance& instance, const std::vector<std::uint8_t>& selected) {
  return total_weight(instance, selected) <= instance.capacity;
}

void repair_knapsack(const KnapsackInstance& instance, std::vector<std::uint8_t>& selected,
                     std::uint64_t seed) {
  require_matching_size(instance, selected);
  Rng rng(seed);
  std::vector<std::size_t> inside;
  std::vector<std::size_t> outside;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    selected[i] = selected[i] ? 1 : 0;
    (selected[i] ? inside : outside).push_back(i);
  }
  // Draws and removes a random element; swap-with-last keeps it O(1) and deterministic.
  const auto draw = [&rng](std::vector<std::size_t>& pool) {
    const std::size_t position = static_cast<std::size_t>(rng.below(pool.size()));
    const std::size_t item = pool[position];
    pool[position] = pool.back();
    pool.pop_back();
    return item;
  };
  // Feasibility is always re-summed in index order, exactly as is_feasible() does, so that the
  // result is feasible by that same test and not just by an incrementally rounded total.
  while (!is_feasible(instance, selected)) {
    const std::size_t item = draw(inside);
    selected[item] = 0;
    outside.push_back(item);
  }
  while (!outside.empty()) {
    const std::size_t item = draw(outside);
    selected[item] = 1;
    if (!is_feasible(instance, selected)) {
      selected[item] = 0;  // the last addition overfilled the knapsack
      break;
    }
  }
}

Repair knapsack_repair(KnapsackInstance instance) {
  auto shared = std::make_shared<const KnapsackInstance>(std::move(instance));
  return [shared](std::vector<std::uint8_t>& bits, std::uint64_t seed) {
    repair_knapsack(*shared, bits, seed);
  };
}

SearchSpace knapsack_search_space(const KnapsackInstance& instance) {
  SearchSpace space;
  for (std::size_t i = 0; i < instance.size(); ++i) {
    std::string name = "item";  // appended: "item" + to_string trips GCC 12's -Wrestrict
    name += std::to_string(i + 1);
    space.parameters.push_back(ParameterSpec{std::move(name), 0.0, 1.0, 1});
  }
  return space;
}

Evaluation KnapsackObjective::evaluate(std::span<const double> values, std::uint64_t,
                                       const Cancellation&) const {
  std::vector<std::uint8_t> selected(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) selected[i] = values[i] >= 0.5 ? 1 : 0;
  const double weight = total_weight(instance_, selected);
  Evaluation evaluation{total_profit(instance_, selected),
                        EvalStatus::ok,
                        "",
                        {{"weight", weight}, {"capacity", instance_.capacity}}};
  if (weight > instance_.capacity) {
    evaluation = {failure_fitness(), EvalStatus::invalid, "the selection exceeds the capacity",
                  evaluation.metrics};
  }
  return evaluation;
}

}  // namespace evocpg
