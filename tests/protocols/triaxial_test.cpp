// Triaxial protocol on the 200-grain fixture sample (made by the CTest fixture).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.hpp"
#include "protocols/triaxial.hpp"

namespace hydem {
namespace {

namespace fs = std::filesystem;
const std::string sample = std::string(HYDEM_TEST_DATA) + "/sample200.h5";
const std::string scene = std::string(HYDEM_SOURCE_DIR) + "/config/scenes/triaxial.yaml";

struct Table {
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> lines;
  std::size_t col(const std::string& n) const { return std::find(cols.begin(), cols.end(), n) - cols.begin(); }
};

Table read_csv(const std::string& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) t.cols.push_back(c);
  while (std::getline(in, line)) {
    t.lines.push_back(line);
    std::stringstream ss(line);
    std::vector<double> r;
    for (std::string c; std::getline(ss, c, ',');) r.push_back(std::stod(c));
    t.rows.push_back(r);
  }
  return t;
}

class Triaxial : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(sample)) << "fixture sample missing: " << sample;
    dir = fs::temp_directory_path() /
          ("hydem_tx_" + std::to_string(::getpid()) + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  TriaxialFiles files(const std::string& name) const {
    return {scene, sample, (dir / (name + ".h5")).string(), (dir / (name + ".csv")).string()};
  }
  fs::path dir;
};

TEST_F(Triaxial, ServoHoldsLateralStressAndAxialStrainFollowsTheRate) {
  TriaxialSettings s;
  s.strain_rate = 50;
  s.end_strain = 0.03;
  const auto f = files("hold");
  const TriaxialSummary sum = run_triaxial(f, {}, s, false, true, "test");
  EXPECT_GT(sum.inertial_number, 0);
  const Table t = read_csv(f.series);
  ASSERT_GE(t.rows.size(), 30u);
  const double t0 = t.rows[0][t.col("time")];
  double worst = 0;
  for (const auto& r : t.rows) {
    const double ea = r[t.col("eps_a")];
    EXPECT_NEAR(ea, 50 * (r[t.col("time")] - t0), 1e-9 + 1e-9 * ea);
    if (ea > 0.001) {
      worst = std::max(worst, std::abs(r[t.col("sigma_xx")] - 1e6) / 1e6);
      worst = std::max(worst, std::abs(r[t.col("sigma_yy")] - 1e6) / 1e6);
    }
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(t.rows.back()[t.col("eps_a")], 0.03, 1e-4);
  // Deviatoric stress was mobilised: this is a real test, not a hold.
  EXPECT_GT(t.rows.back()[t.col("q")], 2e5);
  EXPECT_FALSE(fs::exists(f.checkpoint()));
}

TEST_F(Triaxial, KilledRunResumesToTheSameRows) {
  const std::string common = std::string(HYDEM_BINARY) + " triaxial --scene " + scene + " --in " + sample +
                             " --strain-rate 5 --end-strain 0.012 --checkpoint-every 0.002 --quiet";
  const auto straight = files("straight");
  ASSERT_EQ(std::system((common + " --out " + straight.output + " --series " + straight.series).c_str()), 0);

  const auto killed = files("killed");
  // Start, wait for a checkpoint to exist and a little more, kill -9 (no chance to
  // clean up: rows written after the checkpoint must be discarded on resume).
  const std::string run = common + " --out " + killed.output + " --series " + killed.series;
  const std::string script = run + " & pid=$!; for i in $(seq 1 6000); do " +
                             "[ -f " + killed.checkpoint() + " ] && break; sleep 0.01; done; " +
                             "sleep 0.2; kill -9 $pid; wait $pid; exit 0";
  ASSERT_EQ(std::system(("bash -c '" + script + "'").c_str()), 0);
  ASSERT_TRUE(fs::exists(killed.checkpoint())) << "run finished before it could be killed";
  ASSERT_FALSE(fs::exists(killed.series));
  const std::string timing = killed.output + ".timing.csv";
  ASSERT_EQ(std::system((run + " --resume --timing " + timing).c_str()), 0);

  const Table a = read_csv(straight.series), b = read_csv(killed.series);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t k = 0; k < a.lines.size(); ++k) EXPECT_EQ(a.lines[k], b.lines[k]) << "row " << k;
  EXPECT_FALSE(fs::exists(killed.checkpoint()));
  // The resumed run reports the whole run's cost: the first sitting up to its checkpoint
  // plus its own (the checkpoint carries it; the final state does not, so it stays reproducible).
  std::ifstream tin(timing);
  std::string line, sittings, total;
  while (std::getline(tin, line)) {
    if (line.rfind("# sittings", 0) == 0) sittings = line;
    if (line.rfind("total,", 0) == 0) total = line;
  }
  ASSERT_EQ(sittings.rfind("# sittings 2, wall_seconds_all_sittings ", 0), 0u) << sittings;
  const double all = std::stod(sittings.substr(sittings.find("all_sittings ") + 13));
  const double own = std::stod(total.substr(6));
  EXPECT_GT(all, own);
  const std::string info = killed.output + ".info.txt";
  ASSERT_EQ(std::system((std::string(HYDEM_BINARY) + " info " + killed.output + " > " + info).c_str()), 0);
  std::ifstream iin(info);
  std::string text((std::istreambuf_iterator<char>(iin)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("elapsed"), std::string::npos) << text;
  EXPECT_EQ(text.find("sittings"), std::string::npos) << text;
}

// A run stopped past its peak is the full run's prefix, up to the first record at least
// the distance past the highest q so far; killed and resumed, it stops at the same record
// (the checkpoint carries the peak).
TEST_F(Triaxial, StopAfterPeakIsThePrefixOfTheFullRun) {
  const std::string common = std::string(HYDEM_BINARY) + " triaxial --scene " + scene + " --in " + sample +
                             " --strain-rate 50 --end-strain 0.03 --record-every 0.001 --checkpoint-every 0.002 --quiet";
  const auto full = files("full");
  ASSERT_EQ(std::system((common + " --out " + full.output + " --series " + full.series).c_str()), 0);
  const Table t = read_csv(full.series);
  const double distance = 0.003;
  std::size_t best = 0, stop = t.rows.size() - 1;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    if (t.rows[k][t.col("q")] > t.rows[best][t.col("q")]) best = k;
    if (t.rows[k][t.col("eps_a")] >= t.rows[best][t.col("eps_a")] + distance - 1e-12) {
      stop = k;
      break;
    }
  }
  ASSERT_LT(stop + 1, t.rows.size()) << "the full run has no record the rule stops at: the test would test nothing";

  const auto stopped = files("stopped");
  const std::string run = common + " --stop-after-peak 0.003 --out " + stopped.output + " --series " + stopped.series;
  const std::string script = run + " & pid=$!; for i in $(seq 1 6000); do " + "[ -f " + stopped.checkpoint() +
                             " ] && break; sleep 0.01; done; kill -9 $pid; wait $pid; exit 0";
  ASSERT_EQ(std::system(("bash -c '" + script + "'").c_str()), 0);
  ASSERT_EQ(std::system((run + " --resume").c_str()), 0);
  const Table u = read_csv(stopped.series);
  ASSERT_EQ(u.lines.size(), stop + 1);
  for (std::size_t k = 0; k <= stop; ++k) EXPECT_EQ(u.lines[k], t.lines[k]) << "row " << k;
  EXPECT_FALSE(fs::exists(stopped.checkpoint()));
}

TEST_F(Triaxial, ResumeWithDifferentSettingsIsRefused) {
  TriaxialSettings s;
  s.strain_rate = 50;
  s.end_strain = 0.004;
  s.checkpoint_every = 0.001;
  const auto f = files("refuse");
  // Make a checkpoint by hand: run to the end, then fake an unfinished run.
  run_triaxial(f, {}, s, false, true, "test");
  TriaxialSettings first = s;
  first.end_strain = 0.0025;
  const auto g = files("refuse2");
  run_triaxial(g, {}, first, false, true, "test");
  fs::copy_file(f.output, g.checkpoint());
  TriaxialSettings other = s;
  other.strain_rate = 25;
  EXPECT_THROW(run_triaxial(g, {}, other, true, true, "test"), Error);
}

TEST_F(Triaxial, BadSettingsAndInputsAreRejected) {
  const auto f = files("bad");
  TriaxialSettings s;
  s.sigma3 = 0;
  EXPECT_THROW(run_triaxial(f, {}, s, false, true, "t"), Error);
  s = TriaxialSettings();
  s.strain_rate = -1;
  try {
    run_triaxial(f, {}, s, false, true, "t");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::bad_input);
    EXPECT_NE(std::string(e.what()).find("--strain-rate"), std::string::npos) << e.what();
  }
  // A state without a cell.
  {
    const std::string cmd = std::string("/usr/bin/python3 -c \"import h5py; f=h5py.File('") + (dir / "nocell.h5").string() +
                            "','w'); f.attrs['format']=b'hydem-state'; import numpy as np; "
                            "f.attrs['format_version']=np.int64(1)\"";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    TriaxialFiles g = f;
    g.input = (dir / "nocell.h5").string();
    try {
      run_triaxial(g, {}, TriaxialSettings(), false, true, "t");
      FAIL();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("no cell"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(f.output));
}

}  // namespace
}  // namespace hydem
