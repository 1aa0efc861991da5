#pragma once

#include <cstddef>
#include <memory>
#include <string>

// MuJoCo's model type (mjModel), declared so that this header does not need MuJoCo's.
struct mjModel_;

namespace evocpg::sim {

// The compiled MuJoCo model of an MJCF document, shared by every World built from the same
// text. A compiled mjModel is read-only while a walk steps it (each walk has its own mjData),
// so sharing it changes nothing a walk computes; it saves the compilation, about a millisecond
// a walk, which the walks of one candidate, one generation and one run would otherwise repeat
// for a model that never changes. Documents that differ (model-error scenarios that scale a
// link's mass, another friction) compile to models of their own: the most recently used few are
// kept, so a run that never repeats a document costs one compilation a World, as it did.
std::shared_ptr<const mjModel_> compiled_mujoco_model(const std::string& mjcf);

// How many documents' models are kept, and forgetting them all: what benchmarks/bench_physics
// compares a first World against.
inline constexpr std::size_t kCompiledMujocoModelsKept = 8;
void forget_compiled_mujoco_models();

}  // namespace evocpg::sim
