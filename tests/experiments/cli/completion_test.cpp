// Shell completion: what `evocpg complete` offers, and the bash script that asks it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/core/store/command.hpp"

namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::Not;
namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class Completion : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = evocpg::testing::fresh_test_directory("evocpg-completion"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> complete(std::vector<std::string> words) {
    words.insert(words.begin(), {"complete", "--"});
    const fs::path log = dir_ / ("complete" + std::to_string(++calls_) + ".txt");
    EXPECT_EQ(evocpg::testing::run_evocpg(words, log), 0);
    return lines_of(evocpg::testing::read_text(log));
  }

  // COMPREPLY of the installed script for `line`, typed with the cursor at its end.
  std::vector<std::string> bash_reply(const std::string& line) {
    const fs::path script = dir_ / "complete.sh";
    const fs::path out = dir_ / "reply.txt";
    std::ofstream(script) << "PATH=" << evocpg::testing::evocpg_executable().parent_path().string()
                          << ":$PATH\n"
                          << "source " << EVOCPG_SOURCE_DIR << "/scripts/evocpg-completion.bash\n"
                          << "COMP_LINE='" << line
                          << "'\nCOMP_POINT=${#COMP_LINE}\n"
                          // bash's own split of the line, '=' a word of its own (COMP_WORDBREAKS).
                          << "COMP_WORDS=($(printf '%s' \"$COMP_LINE\" | sed 's/=/ = /g'))\n"
                          << "[[ $COMP_LINE == *' ' ]] && COMP_WORDS+=('')\n"
                          << "[[ $COMP_LINE == *= ]] && COMP_WORDS+=('')\n"
                          << "COMP_CWORD=$((${#COMP_WORDS[@]} - 1))\n"
                          << "_evocpg\nprintf '%s\\n' \"${COMPREPLY[@]}\" > " << out.string()
                          << "\n";
    const int status = std::system(("bash " + script.string()).c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    std::vector<std::string> reply = lines_of(evocpg::testing::read_text(out));
    std::erase(reply, "");
    return reply;
  }

  fs::path dir_;
  int calls_ = 0;
};

TEST_F(Completion, OffersSubcommandsButNotItsOwn) {
  const auto top = complete({""});
  EXPECT_THAT(top, Contains("run"));
  EXPECT_THAT(top, Contains("worker"));
  EXPECT_THAT(top, Contains("config"));
  EXPECT_THAT(top, Contains("status"));
  EXPECT_THAT(top, Not(Contains("complete")));
  EXPECT_THAT(complete({"re"}), ElementsAre("report", "resume"));
  EXPECT_THAT(complete({"config", ""}), ElementsAre("check", "reference", "show"));
  EXPECT_THAT(complete({"experiment", "fig"}), ElementsAre("fig6", "fig7", "fig8"));
}

TEST_F(Completion, OffersTheOptionsOfTheCommandReached) {
  EXPECT_THAT(complete({"run", "--o"}), ElementsAre("--out"));
  EXPECT_THAT(complete({"config", "reference", "--m"}), ElementsAre("--markdown"));
  // After an option that takes a value, the shell completes a file name.
  EXPECT_THAT(complete({"run", "--out", ""}), IsEmpty());
  // The config file itself is a file name too.
  EXPECT_THAT(complete({"run", ""}), IsEmpty());
}

TEST_F(Completion, OffersConfigKeysAndTheirChoicesAfterTheFile) {
  EXPECT_THAT(complete({"run", "f.yaml", "cpg.ta"}), ElementsAre("cpg.tau=", "cpg.tau_ratio="));
  EXPECT_THAT(complete({"sweep", "--out", "d", "s.yaml", "evaluator.kind="}),
              ElementsAre("evaluator.kind=dds", "evaluator.kind=local"));
  EXPECT_THAT(complete({"config", "check", "f.yaml", "feedback.enabled=t"}),
              ElementsAre("feedback.enabled=true"));
  EXPECT_THAT(complete({"run", "f.yaml", "no.such"}), IsEmpty());
}

TEST_F(Completion, TheBashScriptRepliesWithWhatFollowsBashsWord) {
  EXPECT_THAT(bash_reply("evocpg con"), ElementsAre("config"));
  EXPECT_THAT(bash_reply("evocpg run f.yaml walk.dur"), ElementsAre("walk.duration="));
  // bash's word after '=' is the value: the reply is the rest of the choice.
  EXPECT_THAT(bash_reply("evocpg run f.yaml evaluator.kind=l"), ElementsAre("local"));
}

}  // namespace
