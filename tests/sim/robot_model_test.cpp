#include "sim/robot_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/leg_ik.hpp"

namespace evocpg::sim {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kModelPath =
    std::filesystem::path(EVOCPG_SOURCE_DIR) / "sim/models/hsr_ix.urdf";

std::string model_text() {
  std::ifstream in(kModelPath);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const RobotModel& hsr_ix() {
  static const RobotModel model = RobotModel::from_file(kModelPath);
  return model;
}

// Replaces the first occurrence of `from` after the first occurrence of `anchor`.
std::string replace_after(std::string text, const std::string& anchor, const std::string& from,
                          const std::string& to) {
  const std::size_t start = text.find(anchor);
  if (start == std::string::npos) throw std::logic_error("anchor not in model: " + anchor);
  const std::size_t at = text.find(from, start);
  if (at == std::string::npos) throw std::logic_error("text not in model: " + from);
  return text.replace(at, from.size(), to);
}

std::string load_error(const std::string& urdf) {
  try {
    (void)RobotModel::from_string(urdf);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "no error";
}

int run_check_urdf(const std::filesystem::path& file) {
  const std::string command =
      std::string("'") + EVOCPG_CHECK_URDF_PROGRAM + "' '" + file.string() + "' >/dev/null 2>&1";
  return std::system(command.c_str());
}

TEST(RobotModelFile, PassesCheckUrdf) {
  if (std::string(EVOCPG_CHECK_URDF_PROGRAM).empty()) {
    GTEST_SKIP() << "check_urdf not found at configure time (Debian: liburdfdom-tools)";
  }
  EXPECT_EQ(run_check_urdf(kModelPath), 0);

  // The checker must be able to say no, or the line above proves nothing.
  const std::filesystem::path broken =
      std::filesystem::path(EVOCPG_BINARY_DIR) / "hsr_ix_without_knee_limit.urdf";
  std::ofstream(broken) << replace_after(model_text(), "<joint name=\"l_knee\"", "<limit ",
                                         "<nolimit ");
  EXPECT_NE(run_check_urdf(broken), 0);
}

TEST(RobotModelFile, TotalMassIs5_5kg) {
  EXPECT_NEAR(hsr_ix().total_mass(), 5.5, 0.055);
}

TEST(RobotModelFile, StandingHeightIs52_8cm) {
  const std::vector<double> zero(hsr_ix().joints().size(), 0.0);
  const std::vector<Eigen::Isometry3d> poses = link_poses(hsr_ix(), zero);
  const VerticalExtent extent = collision_vertical_extent(hsr_ix(), poses);
  EXPECT_NEAR(extent.highest - extent.lowest, 0.528, 1e-9);
}

TEST(RobotModelFile, Has26RevoluteJoints12InTheLegs) {
  const RobotModel& model = hsr_ix();
  ASSERT_EQ(model.joint_count(), 26);
  EXPECT_EQ(model.link_count(), 27);
  int leg = 0;
  int upper_body = 0;
  for (const Joint& joint : model.joints()) {
    EXPECT_EQ(joint.type, JointType::revolute) << joint.name;
    (joint.group == JointGroup::leg ? leg : upper_body) += 1;
  }
  EXPECT_EQ(leg, 12);
  EXPECT_EQ(upper_body, 14);
  EXPECT_EQ(model.joint(model.joint_index("l_shoulder_pitch")).group, JointGroup::upper_body);
  EXPECT_EQ(model.joint(model.joint_index("r_ankle_roll")).group, JointGroup::leg);
}

TEST(RobotModelFile, LegMotorsAreStifferThanServos) {
  for (const Joint& joint : hsr_ix().joints()) {
    if (joint.group == JointGroup::leg) {
      EXPECT_GE(joint.effort, 6.0) << joint.name;
      EXPECT_LE(joint.effort, 10.0) << joint.name;
    } else {
      EXPECT_GE(joint.effort, 1.0) << joint.name;
      EXPECT_LE(joint.effort, 2.0) << joint.name;
    }
    EXPECT_GT(joint.velocity, 4.0) << joint.name;
    EXPECT_LT(joint.velocity, 8.0) << joint.name;
    EXPECT_LT(joint.lower, joint.upper) << joint.name;
  }
}

TEST(RobotModelFile, LinksAreStoredParentFirst) {
  const RobotModel& model = hsr_ix();
  EXPECT_EQ(model.link(0).name, "pelvis");
  for (int j = 0; j < model.joint_count(); ++j) {
    EXPECT_EQ(model.joint(j).child_link, j + 1) << model.joint(j).name;
    EXPECT_LT(model.joint(j).parent_link, model.joint(j).child_link) << model.joint(j).name;
    EXPECT_EQ(model.link(j + 1).parent_joint, j);
  }
}

TEST(RobotModelFile, LegGeometry) {
  for (Side side : kSides) {
    const LegChain& leg = hsr_ix().leg(side);
    const double lateral = side == Side::left ? 0.043 : -0.043;
    EXPECT_NEAR(leg.hip_in_pelvis.x(), 0.0, 1e-12);
    EXPECT_NEAR(leg.hip_in_pelvis.y(), lateral, 1e-12);
    EXPECT_NEAR(leg.hip_in_pelvis.z(), -0.030, 1e-12);
    EXPECT_NEAR(leg.thigh_length, 0.125, 1e-12);
    EXPECT_NEAR(leg.shank_length, 0.125, 1e-12);
    EXPECT_NEAR(leg.ankle_to_sole, 0.030, 1e-12);
  }
}

TEST(RobotModelFile, WalkingReadyPoseHasZc0_2395) {
  const RobotModel& model = hsr_ix();
  // The pose as the URDF header states it, put through the generic tree kinematics (joint
  // origins straight from the file, not the leg IK's link lengths).
  const double theta = std::acos(0.838);
  std::vector<double> pose(model.joints().size(), 0.0);
  for (const char* prefix : {"l_", "r_"}) {
    pose[static_cast<std::size_t>(model.joint_index(std::string(prefix) + "hip_pitch"))] = -theta;
    pose[static_cast<std::size_t>(model.joint_index(std::string(prefix) + "knee"))] = 2 * theta;
    pose[static_cast<std::size_t>(model.joint_index(std::string(prefix) + "ankle_pitch"))] = -theta;
  }
  const std::vector<Eigen::Isometry3d> poses = link_poses(model, pose);
  for (Side side : kSides) {
    const Eigen::Isometry3d& foot = poses[static_cast<std::size_t>(model.foot(side).link)];
    EXPECT_NEAR(foot.translation().z(), -0.2395, 1e-12);  // the foot frame sits at the ankle
    EXPECT_NEAR(foot.translation().x(), 0.0, 1e-12);
    EXPECT_TRUE(foot.linear().isIdentity(1e-12));  // sole flat
  }
  EXPECT_NEAR(collision_vertical_extent(model, poses).lowest, -(0.2395 + 0.030), 1e-12);

  // The IK finds the same pose from Zc alone.
  const std::vector<double> solved = walking_ready_pose(model, 0.2395);
  for (std::size_t j = 0; j < pose.size(); ++j) {
    EXPECT_NEAR(solved[j], pose[j], 1e-12) << model.joint(static_cast<int>(j)).name;
  }
}

TEST(RobotModelFile, FourFsrPadsAtTheSoleCorners) {
  for (Side side : kSides) {
    const Foot& foot = hsr_ix().foot(side);
    const Link& link = hsr_ix().link(foot.link);
    EXPECT_EQ(link.name, side == Side::left ? "l_foot" : "r_foot");
    EXPECT_EQ(link.collisions.size(), 4u);  // the pads are the sole's only contact geometry
    for (int pad = 0; pad < kPadCount; ++pad) {
      const FsrPad& fsr = foot.pads[static_cast<std::size_t>(pad)];
      EXPECT_EQ(link.collisions[static_cast<std::size_t>(fsr.collision_index)].name,
                kPadCollisionNames[static_cast<std::size_t>(pad)]);
      const bool front =
          pad == static_cast<int>(Pad::front_left) || pad == static_cast<int>(Pad::front_right);
      const bool left =
          pad == static_cast<int>(Pad::front_left) || pad == static_cast<int>(Pad::back_left);
      EXPECT_NEAR(fsr.center.x(), front ? 0.04 : -0.04, 1e-12);
      EXPECT_NEAR(fsr.center.y(), left ? 0.0225 : -0.0225, 1e-12);
      EXPECT_NEAR(fsr.center.z() - 0.5 * fsr.size.z(), -0.030, 1e-12);
    }
  }
}

TEST(RobotModelErrors, MeshGeometryNamesTheLink) {
  const std::string urdf = replace_after(model_text(), "<link name=\"head\">", "<collision>",
                                         "<collision><geometry><mesh filename=\"head.stl\"/>"
                                         "</geometry></collision><collision>");
  EXPECT_EQ(load_error(urdf), "link 'head': mesh geometry is not supported");
}

TEST(RobotModelErrors, MissingLimitNamesTheJoint) {
  const std::string urdf =
      replace_after(model_text(), "<joint name=\"l_knee\"", "<limit ", "<nolimit ");
  EXPECT_THAT(load_error(urdf), HasSubstr("URDF parse error"));
  EXPECT_THAT(load_error(urdf), HasSubstr("l_knee"));
}

TEST(RobotModelErrors, BrokenXmlIsAParseError) {
  const std::string text = model_text();
  EXPECT_THAT(load_error(text.substr(0, text.size() / 2)), HasSubstr("URDF parse error"));
}

TEST(RobotModelErrors, FloatingJointIsUnsupported) {
  const std::string urdf = replace_after(model_text(), "<joint name=\"waist_yaw\"",
                                         "type=\"revolute\"", "type=\"floating\"");
  EXPECT_EQ(load_error(urdf), "joint 'waist_yaw': floating joints are not supported");
}

TEST(RobotModelErrors, NonPhysicalInertiaNamesTheLink) {
  const std::string urdf =
      replace_after(model_text(), "<link name=\"torso\">", "ixx=\"", "ixx=\"1");
  EXPECT_EQ(load_error(urdf),
            "link 'torso': inertia violates the triangle inequality of principal moments");
  const std::string negative =
      replace_after(model_text(), "<link name=\"head\">", "<mass value=\"", "<mass value=\"-");
  EXPECT_EQ(load_error(negative), "link 'head': mass must be positive");
}

TEST(RobotModelErrors, MissingPadNamesTheFoot) {
  const std::string urdf =
      replace_after(model_text(), "<link name=\"r_foot\">", "fsr_back_right", "fsr_back_rigth");
  EXPECT_EQ(load_error(urdf), "link 'r_foot': no collision named 'fsr_back_right'");
}

TEST(RobotModelErrors, LegStructureIsChecked) {
  const std::string renamed = replace_after(model_text(), "<joint name=\"l_knee\"",
                                            "name=\"l_knee\"", "name=\"l_knee_joint\"");
  EXPECT_THAT(load_error(renamed), HasSubstr("joint 'l_knee': not found"));
  const std::string offset = replace_after(model_text(), "<joint name=\"r_knee\"",
                                           "xyz=\"0 0 -0.125\"", "xyz=\"0.01 0 -0.125\"");
  EXPECT_EQ(load_error(offset), "joint 'r_knee': the knee must be straight below the hip point");
}

TEST(RobotModelErrors, JointLoopIsAParseError) {
  const std::string urdf = replace_after(model_text(), "<joint name=\"neck_pitch\"",
                                         "<child link=\"head\"/>", "<child link=\"neck_link\"/>");
  EXPECT_THAT(load_error(urdf), HasSubstr("URDF parse error"));
  EXPECT_THAT(load_error(urdf), HasSubstr("root"));
}

TEST(RobotModelErrors, PercentSignIsRefusedBeforeUrdfdomReadsItAsAFormat) {
  const std::string urdf = replace_after(model_text(), "<link name=\"head\">", "<collision>",
                                         "<!-- 100% --><collision name=\"%s%n\">");
  EXPECT_THAT(load_error(urdf), HasSubstr("URDF parse error: line "));
  EXPECT_THAT(load_error(urdf), HasSubstr("'%' is not accepted"));
  // In a comment it is harmless (the model's own comments have one).
  EXPECT_EQ(load_error(replace_after(model_text(), "<link name=\"head\">", "<collision>",
                                     "<!-- 100% --><collision>")),
            "no error");
}

// The check reads the document as urdfdom's XML parser decodes it, so no spelling of '%' that
// the parser turns into one reaches urdfdom.
TEST(RobotModelErrors, PercentSignIsRefusedHoweverTheDocumentSpellsIt) {
  const std::string character_reference = replace_after(
      model_text(), "<link name=\"head\">", "<collision>", "<collision name=\"&#37;s&#x25;n\">");
  EXPECT_THAT(load_error(character_reference),
              HasSubstr("attribute 'name' of <collision>: '%' is not accepted"));
  const std::string comment_opener_in_an_attribute =
      replace_after(model_text(), "<link name=\"head\">", "<collision>",
                    "<collision name=\"<!--\"><origin xyz=\"0 0 1%0\"/><!-- -->");
  EXPECT_THAT(load_error(comment_opener_in_an_attribute),
              HasSubstr("attribute 'xyz' of <origin>: '%' is not accepted"));
  const std::string cdata_text = replace_after(model_text(), "<link name=\"head\">", "<collision>",
                                               "<collision><![CDATA[%s]]>");
  EXPECT_THAT(load_error(cdata_text), HasSubstr("text of <collision>: '%' is not accepted"));
}

TEST(RobotModelErrors, PercentSignErrorNamesTheLine) {
  const std::string urdf = replace_after(model_text(), "<link name=\"head\">", "<collision>",
                                         "<collision name=\"100%\">");
  const auto line_of_head =
      1 +
      std::count(urdf.begin(),
                 urdf.begin() + static_cast<std::ptrdiff_t>(urdf.find("<collision name=\"100%\">")),
                 '\n');
  EXPECT_THAT(load_error(urdf), HasSubstr("line " + std::to_string(line_of_head) + ": "));
}

TEST(RobotModelErrors, MissingFileNamesThePath) {
  EXPECT_THROW(RobotModel::from_file("/nonexistent/robot.urdf"), std::runtime_error);
}

}  // namespace
}  // namespace evocpg::sim
