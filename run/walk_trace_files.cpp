#include "run/walk_trace_files.hpp"

#include <fmt/format.h>

#include "core/config/key_declarations.hpp"
#include "objectives/f2_objective.hpp"

namespace evocpg {

std::vector<config::FieldSpec> trace_keys() {
  using namespace config::declare;
  return {
      presentation(
          real("trace.duration", 10.0, above(0), at_most(kOneDay), "s", "Length of a trace.")),
      presentation(integer("trace.every", 10, at_least(1), at_most(1e9),
                           "Write every n-th integration step.")),
  };
}

std::vector<config::CountLimit> trace_count_limits() {
  using namespace config::declare;
  return {at_most_count("rows of a trace", {sum_of({"trace.duration"}), over("cpg.dt")},
                        kMaxStoredSamples)};
}

void write_walk_csv(std::ostream& out, const std::vector<sim::WalkSample>& samples,
                    std::size_t every) {
  out << "t,y1,y2,y3,y4,y5,y6,y7,y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds,pitch,roll,"
         "pelvis_x,pelvis_y,pelvis_z,fsr_l_fl,fsr_l_fr,fsr_l_bl,fsr_l_br,fsr_r_fl,fsr_r_fr,"
         "fsr_r_bl,fsr_r_br,contact_l,contact_r\n";
  for (std::size_t i = 0; i < samples.size(); i += every) {
    const sim::WalkSample& s = samples[i];
    out << fmt::format("{}", s.t);
    for (double y : s.y) out << fmt::format(",{}", y);
    const cpg::GaitPose& p = s.pose;
    out << fmt::format(",{},{},{},{},{},{},{},{}", p.pzl, p.pzr, p.pxl, p.pxr, p.py, p.theta_l,
                       p.theta_r, p.double_support ? 1 : 0);
    out << fmt::format(",{},{},{},{},{}", s.pitch, s.roll, s.pelvis.x(), s.pelvis.y(),
                       s.pelvis.z());
    for (const auto& foot : s.pads) {
      for (double f : foot) out << fmt::format(",{}", f);
    }
    out << fmt::format(",{},{}\n", s.loaded[0] ? 1 : 0, s.loaded[1] ? 1 : 0);
  }
}

nlohmann::json walk_skeleton(const sim::RobotModel& model,
                             const std::vector<sim::WalkSample>& samples, std::size_t every) {
  nlohmann::json links = nlohmann::json::array();
  for (const sim::Link& link : model.links()) {
    const int parent = link.parent_joint < 0 ? -1 : model.joint(link.parent_joint).parent_link;
    links.push_back({{"name", link.name}, {"parent", parent}});
  }
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t i = 0; i < samples.size(); i += every) {
    const sim::WalkSample& s = samples[i];
    nlohmann::json points = nlohmann::json::array();
    for (const Eigen::Vector3d& p : s.link_origins) points.push_back({p.x(), p.y(), p.z()});
    frames.push_back({{"t", s.t},
                      {"pelvis_double_support", s.pose.double_support},
                      {"points", std::move(points)}});
  }
  return {{"links", std::move(links)}, {"frames", std::move(frames)}};
}

TracedWalk trace_walk(const config::Config& config, std::ostream& csv, std::ostream* skeleton) {
  const auto every = static_cast<std::size_t>(config.integer("trace.every"));
  const F2Objective objective(config);
  const sim::WalkResult walk = objective.walk(true);
  write_walk_csv(csv, walk.trace, every);
  if (skeleton != nullptr)
    *skeleton << walk_skeleton(objective.robot(), walk.trace, every).dump() << "\n";
  return {walk.evaluation, (walk.trace.size() + every - 1) / every};
}

}  // namespace evocpg
