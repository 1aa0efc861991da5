// Beyond the paper: the best walk of Fig. 8 (QEA-tuned feedback) as an animated GIF, seen
// from the side and from the front, drawn from the link positions of its trace.
#include "experiments/paper/paper_experiment.hpp"

namespace evocpg::paper {

void animation(Experiment& experiment) {
  std::vector<std::string> overrides = feedback_overrides(tuned_gains(experiment));
  overrides.push_back("walk.duration=8");
  const config::Config config = experiment.load(kFig8Config, overrides);
  const sim::WalkResult walk = experiment.walk(config, true);
  // 40 ms between frames: 25 frames per second of walking.
  experiment.write_skeleton(walk, config, "best_walk_skeleton.json", 40);
  experiment.record({{"walk_duration", config.real("walk.duration")}, {"frame_period", 0.04}});
  experiment.plot("animate_walk.py", {experiment.file("best_walk_skeleton.json").string(),
                                      experiment.file("best_walk.gif").string(), "--title",
                                      "HSR-IX, Fig. 8 gait with QEA-tuned feedback"});
}

}  // namespace evocpg::paper
