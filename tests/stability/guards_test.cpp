// Hard cases stay stable, or stop early with a clear message and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const std::string sample = std::string(HYDEM_TEST_DATA) + "/sample200.h5";
const std::string src = HYDEM_SOURCE_DIR;

struct Result {
  int code;
  std::string output;
};

class Guards : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(sample));
    dir = fs::temp_directory_path() /
          ("hydem_guard_" + std::to_string(::getpid()) + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& n) const { return (dir / n).string(); }
  Result hydem(const std::string& args) const {
    const std::string out = path("out.txt");
    const int st = std::system((std::string(HYDEM_BINARY) + " " + args + " > " + out + " 2>&1").c_str());
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
  }
  std::string triaxial(const std::string& name, const std::string& extra, const std::string& in = sample,
                       const std::string& scene = "/config/scenes/triaxial.yaml") const {
    return "triaxial --quiet --scene " + src + scene + " --in " + in + " --out " + path(name + ".h5") + " --series " +
           path(name + ".csv") + " --strain-rate 50 " + extra;
  }
  fs::path dir;
};

TEST_F(Guards, TimeStepFarAboveTheStableLimitIsStoppedBeforeAnyNaNIsWritten) {
  // 40x the Rayleigh time: the explicit scheme blows up within a few steps.
  const Result r = hydem(triaxial("blow", "--end-strain 0.002 --set timestep.method=fixed --set timestep.dt=3e-6"));
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("numerical instability at step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("after stage"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("blow.h5")));
  EXPECT_FALSE(fs::exists(path("blow.csv")));
}

TEST_F(Guards, TimeStepJustBelowTheStableLimitRuns) {
  // Safety 0.9 of the Rayleigh time (the default is 0.3): runs, finite, servo holds.
  const Result r = hydem(triaxial("edge", "--end-strain 0.005 --set timestep.safety=0.9"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(path("edge.csv"));
  std::string line, last;
  std::getline(in, line);
  while (std::getline(in, line)) last = line;
  EXPECT_EQ(last.find("nan"), std::string::npos);
  EXPECT_EQ(last.find("inf"), std::string::npos);
}

TEST_F(Guards, DeepOverlapsAreCaughtByTheWatchdog) {
  // Two spheres overlapping by 60 % of their radius (above the default limit 0.5, which
  // loaded soft hydrates approach: loaded_hydrate_chain_test), imported with a loose tolerance.
  {
    std::ofstream f(path("deep.txt"));
    f << "# cell 1e-3 1e-3 1e-3\n3e-4 5e-4 5e-4 1e-4\n" << 3e-4 + 1.4e-4 << " 5e-4 5e-4 1e-4\n";
  }
  ASSERT_EQ(hydem("import " + path("deep.txt") + " --overlap-tolerance 0.7 --out " + path("deep.h5")).code, 0);
  const Result r = hydem("run --scene " + src + "/config/scenes/isotropic_hold.yaml --in " + path("deep.h5") +
                         " --out " + path("deep_out.h5") + " --steps 20 --quiet");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("overlap by 0.6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particles 0 and 1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("deep_out.h5")));
  // The same run with the watchdog limit raised is allowed (a documented choice).
  const Result ok = hydem("run --scene " + src + "/config/scenes/isotropic_hold.yaml --in " + path("deep.h5") +
                          " --out " + path("deep_ok.h5") + " --steps 20 --quiet --set guards.max_overlap=0.8");
  EXPECT_EQ(ok.code, 0) << ok.output;
}

TEST_F(Guards, HydrateFrictionAboveTwoRunsStably) {
  // delta = 2: sand-hydrate contacts use min(0.75, 2) = 0.75 (tests/unit); the run is
  // stable and finite. Hydrate-hydrate contacts keep mu = 2 (min of their own
  // materials), so it does not reproduce delta = 0.75 to the bit (docs/modelling-choices.md).
  ASSERT_EQ(hydem("seed --quiet --in " + sample + " --k 0.2 --out " + path("seeded.h5")).code, 0);
  const Result r = hydem(triaxial("d2", "--end-strain 0.003 --set materials.hydrate.friction=2", path("seeded.h5"),
                                  "/config/scenes/triaxial_hydrate.yaml"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(path("d2.csv"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 3);
}

}  // namespace
