// Faults lose nothing: SIGTERM checkpoints and exits non-zero, --resume continues to the
// same rows; an unwritable output is a clear error before any work is done.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const std::string sample = std::string(HYDEM_TEST_DATA) + "/sample200.h5";
const std::string scene = std::string(HYDEM_SOURCE_DIR) + "/config/scenes/triaxial.yaml";

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(sample));
    dir = fs::temp_directory_path() /
          ("hydem_fault_" + std::to_string(::getpid()) + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& n) const { return (dir / n).string(); }
  std::string cmd(const std::string& name) const {
    return std::string(HYDEM_BINARY) + " triaxial --quiet --scene " + scene + " --in " + sample +
           " --strain-rate 5 --end-strain 0.008 --checkpoint-every 0.002 --out " + path(name + ".h5") + " --series " +
           path(name + ".csv");
  }
  fs::path dir;
};

TEST_F(Faults, SigtermWritesACheckpointExitsNonZeroAndResumesExactly) {
  ASSERT_EQ(std::system(cmd("straight").c_str()), 0);
  // Start, wait for the run to be under way (first checkpoint), then SIGTERM.
  const std::string ck = path("term.h5") + ".checkpoint.h5";
  const std::string script = cmd("term") + " & pid=$!; for i in $(seq 1 6000); do [ -f " + ck +
                             " ] && break; sleep 0.01; done; sleep 0.1; kill -TERM $pid; wait $pid; echo $? > " +
                             path("rc.txt");
  std::system(("bash -c '" + script + "'").c_str());
  EXPECT_EQ(std::stoi(slurp(path("rc.txt"))), 130);
  ASSERT_TRUE(fs::exists(ck));
  EXPECT_FALSE(fs::exists(path("term.h5")));
  EXPECT_FALSE(fs::exists(path("term.csv")));
  ASSERT_EQ(std::system((cmd("term") + " --resume").c_str()), 0);
  EXPECT_EQ(slurp(path("straight.csv")), slurp(path("term.csv")));
  EXPECT_FALSE(fs::exists(ck));
}

TEST_F(Faults, UnwritableOutputIsAClearErrorBeforeAnyWork) {
  const std::string out = path("readonly/sub/x.h5");
  const std::string run = std::string(HYDEM_BINARY) + " triaxial --quiet --scene " + scene + " --in " + sample +
                          " --out " + out + " > " + path("msg.txt") + " 2>&1";
  const int st = std::system(run.c_str());
  EXPECT_EQ(WEXITSTATUS(st), 3);
  const std::string msg = slurp(path("msg.txt"));
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  EXPECT_NE(msg.find("x.h5"), std::string::npos) << msg;
  // A directory without write permission (as root, permissions are not enforced, so
  // only check when they are).
  fs::create_directories(path("ro"));
  fs::permissions(path("ro"), fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(path("ro").c_str(), W_OK) != 0) {
    const int st2 = std::system((std::string(HYDEM_BINARY) + " import " + sample + " --out " + path("ro/y.h5") + " > /dev/null 2>&1").c_str());
    EXPECT_NE(WEXITSTATUS(st2), 0);
  }
  fs::permissions(path("ro"), fs::perms::owner_all);
}

TEST_F(Faults, EarlierResultsSurviveAFailedRun) {
  ASSERT_EQ(std::system(cmd("keep").c_str()), 0);
  const std::string before = slurp(path("keep.csv"));
  // Same outputs, a bad setting: refused, and the earlier files are untouched.
  const int st = std::system((cmd("keep") + " --overwrite --set timestep.safety=7 > /dev/null 2>&1").c_str());
  EXPECT_NE(WEXITSTATUS(st), 0);
  EXPECT_EQ(slurp(path("keep.csv")), before);
  EXPECT_TRUE(fs::exists(path("keep.h5")));
}

}  // namespace
