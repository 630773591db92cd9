// Bad input through the real executable: non-zero exit, a message naming the file and
// the key or line, and nothing written under the output name.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/hdf5_file.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string output;
};

class CliBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("hydem_cli_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    write("good.txt", "# cell 1e-3 1e-3 1e-3\n2e-4 2e-4 2e-4 1e-4\n6e-4 6e-4 6e-4 1e-4\n");
    write("scene.yaml",
          "materials:\n  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: 0.75}\n"
          "groups:\n  sand: {material: sand}\neffects:\n  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n");
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  Result run(const std::string& args) const {
    const std::string out = path("cli_output.txt");
    const std::string cmd = std::string(HYDEM_BINARY) + " " + args + " > " + out + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
  }

  void expect_rejected(const std::string& args, const std::vector<std::string>& mentions, const std::string& output_file) {
    const Result r = run(args);
    EXPECT_NE(r.code, 0) << r.output;
    EXPECT_LT(r.code, 128) << "crashed: " << r.output;
    for (const auto& m : mentions) EXPECT_NE(r.output.find(m), std::string::npos) << "missing '" << m << "' in: " << r.output;
    EXPECT_FALSE(fs::exists(output_file)) << output_file << " was written";
  }

  fs::path dir;
};

TEST_F(CliBadInput, MissingFile) {
  expect_rejected("import " + path("nope.txt") + " --out " + path("o.h5"), {"nope.txt", "cannot open"}, path("o.h5"));
}

TEST_F(CliBadInput, NegativeRadiusNamesTheLine) {
  write("neg.txt", "# cell 1e-3 1e-3 1e-3\n2e-4 2e-4 2e-4 1e-4\n6e-4 6e-4 6e-4 -1e-4\n");
  expect_rejected("import " + path("neg.txt") + " --out " + path("o.h5"), {"neg.txt", "line 3", "radius"}, path("o.h5"));
}

TEST_F(CliBadInput, NanInATextFileNamesTheLine) {
  write("nan.txt", "# cell 1e-3 1e-3 1e-3\n2e-4 nan 2e-4 1e-4\n");
  expect_rejected("import " + path("nan.txt") + " --out " + path("o.h5"), {"nan.txt", "line 2", "non-finite"}, path("o.h5"));
}

TEST_F(CliBadInput, MalformedLineAndMissingCell) {
  write("bad.txt", "# cell 1e-3 1e-3 1e-3\n2e-4 2e-4 1e-4\n");
  expect_rejected("import " + path("bad.txt") + " --out " + path("o.h5"), {"bad.txt", "line 2"}, path("o.h5"));
  write("nocell.txt", "2e-4 2e-4 2e-4 1e-4\n");
  expect_rejected("import " + path("nocell.txt") + " --out " + path("o.h5"), {"nocell.txt", "# cell"}, path("o.h5"));
}

TEST_F(CliBadInput, OverlappingSpheresBeyondTheTolerance) {
  write("ov.txt", "# cell 1e-3 1e-3 1e-3\n2e-4 2e-4 2e-4 1e-4\n3.8e-4 2e-4 2e-4 1e-4\n");
  expect_rejected("import " + path("ov.txt") + " --out " + path("o.h5"), {"ov.txt", "overlap", "lines 2 and 3"}, path("o.h5"));
  write("dup.txt", "# cell 1e-3 1e-3 1e-3\n2e-4 2e-4 2e-4 1e-4\n2e-4 2e-4 2e-4 1e-4\n");
  expect_rejected("import " + path("dup.txt") + " --out " + path("o.h5"), {"dup.txt", "overlap"}, path("o.h5"));
}

TEST_F(CliBadInput, SceneProblemsNameFileAndKey) {
  ASSERT_EQ(run("import " + path("good.txt") + " --out " + path("s.h5")).code, 0);
  write("malformed.yaml", "materials:\n  sand: {shear_modulus: 3e10\n");
  expect_rejected("run --scene " + path("malformed.yaml") + " --in " + path("s.h5") + " --out " + path("o.h5") + " --steps 1",
                  {"malformed.yaml", "line"}, path("o.h5"));
  write("unknown.yaml", "materials:\n  sand: {shear_modulus: 3e10, poisson: 0.2, density: 2600}\ngroups:\n  sand: {}\nloads: 1\n");
  expect_rejected("run --scene " + path("unknown.yaml") + " --in " + path("s.h5") + " --out " + path("o.h5") + " --steps 1",
                  {"unknown.yaml", "loads", "unknown key"}, path("o.h5"));
  expect_rejected("run --scene " + path("scene.yaml") + " --in " + path("s.h5") + " --out " + path("o.h5") +
                      " --steps 1 --set effects.local_damping.coefficient=0.3",
                  {"effects.local_damping", "undeclared"}, path("o.h5"));
  expect_rejected("run --scene " + path("scene.yaml") + " --in " + path("s.h5") + " --out " + path("o.h5") +
                      " --steps 1 --set materials.sand.poisson=0.6",
                  {"materials.sand.poisson", "(-1, 0.5)"}, path("o.h5"));
}

TEST_F(CliBadInput, TruncatedForeignAndNewerStateFiles) {
  ASSERT_EQ(run("import " + path("good.txt") + " --out " + path("s.h5")).code, 0);
  const auto size = fs::file_size(path("s.h5"));
  fs::copy_file(path("s.h5"), path("trunc.h5"));
  fs::resize_file(path("trunc.h5"), size / 2);
  expect_rejected("info " + path("trunc.h5"), {"trunc.h5"}, path("none"));
  write("foreign.h5", "this is not hdf5");
  expect_rejected("info " + path("foreign.h5"), {"foreign.h5", "not an HDF5 file"}, path("none"));
  {
    auto f = hydem::h5::File::create(path("newer.h5"));
    f.attr("/", "format", std::string("hydem-state"));
    f.attr("/", "format_version", std::int64_t(99));
  }
  expect_rejected("info " + path("newer.h5"), {"newer.h5", "newer than this hydem reads"}, path("none"));
}

TEST_F(CliBadInput, ExistingOutputIsNeverOverwrittenSilently) {
  ASSERT_EQ(run("import " + path("good.txt") + " --out " + path("s.h5")).code, 0);
  const auto before = fs::last_write_time(path("s.h5"));
  const Result r = run("import " + path("good.txt") + " --out " + path("s.h5"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("refusing to overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(path("s.h5")), before);
}

TEST_F(CliBadInput, ValidRunWorksAndWritesItsOutputs) {
  ASSERT_EQ(run("import " + path("good.txt") + " --out " + path("s.h5")).code, 0);
  const Result r = run("run --scene " + path("scene.yaml") + " --in " + path("s.h5") + " --out " + path("o.h5") +
                       " --steps 50 --series " + path("o.csv") + " --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("o.h5")));
  EXPECT_TRUE(fs::exists(path("o.xmf")));
  EXPECT_TRUE(fs::exists(path("o.csv")));
  EXPECT_FALSE(fs::exists(path("o.csv.partial")));
}

}  // namespace
