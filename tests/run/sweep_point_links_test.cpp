// The links that name a sweep's point directories by their swept values.
#include "run/sweep_point_links.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/core/store/command.hpp"

namespace evocpg {
namespace {

namespace fs = std::filesystem;

TEST(SweepPointLinkName, IsHydrasOverrideFormInTheSweptOrder) {
  EXPECT_EQ(sweep_point_link_name({{"seed", "1"}, {"cpg.tau", "0.8"}}), "seed=1,cpg.tau=0.8");
}

TEST(SweepPointLinkName, WritesASlashAndAPercentSoThatNamesStayApart) {
  EXPECT_EQ(sweep_point_link_name({{"sim.robot", "models/a%b.urdf"}}),
            "sim.robot=models%2Fa%25b.urdf");
  EXPECT_NE(sweep_point_link_name({{"k", "a/b"}}), sweep_point_link_name({{"k", "a%2Fb"}}));
}

TEST(SweepPointLinkName, NoneWhenLongerThanAFileName) {
  EXPECT_EQ(sweep_point_link_name({{"k", std::string(253, 'x')}}), "k=" + std::string(253, 'x'));
  EXPECT_EQ(sweep_point_link_name({{"k", std::string(254, 'x')}}), std::nullopt);
}

class SweepPointLink : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::fresh_test_directory("evocpg-sweep-links");
    fs::create_directories(dir_ / "0123456789abcdef");
    fs::create_directories(dir_ / "fedcba9876543210");
  }
  void TearDown() override { fs::remove_all(dir_); }

  ino_t inode_of(const fs::path& link) const {
    struct stat status {};
    EXPECT_EQ(::lstat(link.c_str(), &status), 0) << link;
    return status.st_ino;
  }

  fs::path dir_;
};

TEST_F(SweepPointLink, IsRelativeToThePointBesideIt) {
  link_sweep_point(dir_, "0123456789abcdef", {{"seed", "1"}});
  const fs::path link = dir_ / "seed=1";
  ASSERT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::read_symlink(link), "0123456789abcdef");
  EXPECT_TRUE(fs::equivalent(link, dir_ / "0123456789abcdef"));
  // Only the link is left: nothing made on the way remains.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 3);
}

TEST_F(SweepPointLink, OneThatNamesThePointAlreadyIsLeftAlone) {
  link_sweep_point(dir_, "0123456789abcdef", {{"seed", "1"}});
  const ino_t made = inode_of(dir_ / "seed=1");
  link_sweep_point(dir_, "0123456789abcdef", {{"seed", "1"}});
  EXPECT_EQ(inode_of(dir_ / "seed=1"), made);
}

TEST_F(SweepPointLink, OneToAnotherPointIsReplacedAndWhatIsNoLinkIsLeftAlone) {
  fs::create_directory_symlink("fedcba9876543210", dir_ / "seed=1");
  link_sweep_point(dir_, "0123456789abcdef", {{"seed", "1"}});
  EXPECT_EQ(fs::read_symlink(dir_ / "seed=1"), "0123456789abcdef");
  std::ofstream(dir_ / "seed=2") << "a user's own file\n";
  link_sweep_point(dir_, "fedcba9876543210", {{"seed", "2"}});
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir_ / "seed=2")));
}

}  // namespace
}  // namespace evocpg
