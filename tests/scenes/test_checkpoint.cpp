// Checkpoint and resume (runtime/stepped_scene.h): a run checkpointed mid-contact while bonds break,
// then resumed, writes byte for byte the outputs of the uninterrupted run; SIGINT leaves a valid,
// resumable checkpoint and complete CSV rows; damaged checkpoints give a clear error, never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "../test_support.h"

namespace fs = std::filesystem;
using icebond::testing::runCli;

namespace {

// A narrow periodic strip jammed against the hull: contact and breaking from the first steps.
const std::string kCaseWithoutInterval =
    " --threads 1 -q --set domain-width=8 upstream-length=3 ice-speed=2 mooring=lumped-mass "
    "ice-gap=0.02 initial-sheet=upstream dt=5e-5";
const std::string kCase = kCaseWithoutInterval + " output-interval=0.01";

using icebond::testing::fileText;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("icebond_ckpt_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

int lastColumnValue(const fs::path& csv, const std::string& column) {
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  std::stringstream h(header), v(last);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(v, value, ','))
    if (name == column) return int(std::stod(value));
  return -1;
}

}  // namespace

TEST(Checkpoint, ResumedMidContactWhileBondsBreakIsBitwiseTheUninterruptedRun) {
  const fs::path whole = freshDir("whole"), split = freshDir("split");
  auto r = runCli("run spar-ice --out " + whole.string() + kCase + " --set duration=0.3");
  ASSERT_EQ(r.code, 0) << r.output;
  r = runCli("run spar-ice --out " + split.string() + kCase + " --set duration=0.15 --checkpoint-every 0.05");
  ASSERT_EQ(r.code, 0) << r.output;
  // the checkpoint is taken in the middle of the interaction: ice on the hull, bonds breaking
  ASSERT_GT(lastColumnValue(split / "timeseries.csv", "hull_contacts"), 0);
  const int brokenAtCheckpoint = lastColumnValue(split / "timeseries.csv", "broken_bonds");
  ASSERT_GT(brokenAtCheckpoint, 0);
  r = runCli("resume " + split.string() + " --duration 0.3 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_GT(lastColumnValue(whole / "timeseries.csv", "broken_bonds"), brokenAtCheckpoint)
      << "bonds must keep breaking after the checkpoint";
  EXPECT_EQ(fileText(whole / "timeseries.csv"), fileText(split / "timeseries.csv"));
  EXPECT_EQ(fileText(whole / "broken_bonds.csv"), fileText(split / "broken_bonds.csv"));
  fs::remove_all(whole);
  fs::remove_all(split);
}

TEST(Checkpoint, SigintLeavesAResumableCheckpointAndCompleteRows) {
  const fs::path whole = freshDir("ref"), cut = freshDir("sigint");
  auto r = runCli("run spar-ice --out " + whole.string() + kCaseWithoutInterval + " --set duration=0.6 output-interval=0.002");
  ASSERT_EQ(r.code, 0) << r.output;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = cut.string();
    execl(ICEBOND_CLI_PATH, ICEBOND_CLI_PATH, "run", "spar-ice", "--out", out.c_str(), "--threads", "1", "-q",
          "--vtk-every", "25", "--set",
          "domain-width=8", "upstream-length=3", "ice-speed=2", "mooring=lumped-mass", "output-interval=0.002",
          "ice-gap=0.02", "initial-sheet=upstream", "dt=5e-5", "duration=0.6", (char*)nullptr);
    _exit(127);
  }
  // interrupt once the run is well under way (a few rows written), long before its end
  for (int k = 0; k < 6000; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream in(cut / "timeseries.csv");
    int lines = 0;
    std::string line;
    while (std::getline(in, line)) ++lines;
    if (lines > 70) break;  // header + rows are flushed every 64 rows
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the run must exit, not die by the signal";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  ASSERT_TRUE(fs::exists(cut / "checkpoint.bin"));
  EXPECT_NE(fileText(cut / "summary.ini").find("complete=false"), std::string::npos);
  // every row is complete: as many fields as the header
  {
    std::ifstream in(cut / "timeseries.csv");
    std::string header, line;
    std::getline(in, header);
    const auto fields = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
    int rows = 0;
    while (std::getline(in, line)) {
      EXPECT_EQ(fields(line), fields(header)) << "row " << rows;
      ++rows;
    }
    EXPECT_GT(rows, 0);
    EXPECT_LT(rows, 301) << "the run was meant to be interrupted before its end";
  }
  // the VTK indexes name only files that exist, and every snapshot's blocks exist
  {
    const std::string pvd = fileText(cut / "scene.pvd");
    std::regex entry("file=\"([^\"]+)\"");
    int snapshots = 0;
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it) {
      const fs::path vtm = cut / (*it)[1].str();
      ASSERT_TRUE(fs::exists(vtm)) << vtm;
      const std::string blocks = fileText(vtm);
      int count = 0;
      for (auto b = std::sregex_iterator(blocks.begin(), blocks.end(), entry); b != std::sregex_iterator(); ++b, ++count)
        EXPECT_TRUE(fs::exists(vtm.parent_path() / (*b)[1].str())) << (*b)[1].str();
      EXPECT_EQ(count, 5) << vtm;
      ++snapshots;
    }
    EXPECT_GT(snapshots, 0);
    const std::string particles = fileText(cut / "particles.pvd");
    EXPECT_EQ(std::distance(std::sregex_iterator(particles.begin(), particles.end(), entry), std::sregex_iterator()),
              snapshots);
  }
  r = runCli("resume " + cut.string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(fileText(whole / "timeseries.csv"), fileText(cut / "timeseries.csv"));
  EXPECT_EQ(fileText(whole / "broken_bonds.csv"), fileText(cut / "broken_bonds.csv"));
  fs::remove_all(whole);
  fs::remove_all(cut);
}

// The checkpoint's bytes are deterministic (the break records' padding is zeroed): the uninterrupted run
// and the run resumed half-way end with the same checkpoint file. And the hash covers the header: a thread
// count edited from 1 to 7 is refused, not resumed silently and not bitwise.
TEST(Checkpoint, BytesAreDeterministicAndTheHashCoversTheHeader) {
  const fs::path whole = freshDir("bytes_whole"), split = freshDir("bytes_split");
  auto r = runCli("run spar-ice --out " + whole.string() + kCase + " --set duration=0.2 --checkpoint-every 0.1");
  ASSERT_EQ(r.code, 0) << r.output;
  r = runCli("run spar-ice --out " + split.string() + kCase + " --set duration=0.1 --checkpoint-every 0.1");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_GT(lastColumnValue(split / "timeseries.csv", "broken_bonds"), 0);  // break records are in the file
  r = runCli("resume " + split.string() + " --duration 0.2 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(fileText(whole / "checkpoint.bin"), fileText(split / "checkpoint.bin"));
  // the header: 13-byte magic, format version (4), two strings (8-byte length + text), then the thread count
  std::string bytes = fileText(split / "checkpoint.bin");
  std::size_t at = 13 + 4;
  for (int k = 0; k < 2; ++k) {
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + at, 8);
    at += 8 + std::size_t(length);
  }
  std::int32_t threads = 0;
  std::memcpy(&threads, bytes.data() + at, 4);
  ASSERT_EQ(threads, 1);
  threads = 7;
  std::memcpy(bytes.data() + at, &threads, 4);
  std::ofstream(split / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
  r = runCli("resume " + split.string() + " --duration 0.3 -q");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("edited"), std::string::npos) << r.output;
  fs::remove_all(whole);
  fs::remove_all(split);
}

// A resume continues the run it checkpointed or nothing: scene.ini edited in a key that changes the physics
// is refused by name (extending the duration stays allowed), and so is a duration that is not a positive
// number or is shorter than the checkpoint's time; a refused resume leaves scene.ini and summary.ini as they were.
TEST(Checkpoint, ResumeRefusesAnEditedRunAndABadDuration) {
  const fs::path dir = freshDir("edited");
  auto r = runCli("run spar-ice --out " + dir.string() + kCase + " --set duration=0.04 --checkpoint-every 0.04");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string ini = fileText(dir / "scene.ini"), summary = fileText(dir / "summary.ini");
  for (const std::string bad : {"-1", "nan", "0.02"}) {
    r = runCli("resume " + dir.string() + " -q --duration " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("'duration'"), std::string::npos) << r.output;
    EXPECT_EQ(fileText(dir / "scene.ini"), ini) << bad;
    EXPECT_EQ(fileText(dir / "summary.ini"), summary) << bad;
  }
  const std::string edited = std::regex_replace(ini, std::regex("\nice-speed = 2\n"), "\nice-speed = 1.5\n");
  ASSERT_NE(edited, ini);
  std::ofstream(dir / "scene.ini", std::ios::trunc) << edited;
  r = runCli("resume " + dir.string() + " -q --duration 0.08");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'ice-speed' = 1.5"), std::string::npos) << r.output;
  EXPECT_EQ(fileText(dir / "scene.ini"), edited);
  std::ofstream(dir / "scene.ini", std::ios::trunc) << ini;
  r = runCli("resume " + dir.string() + " -q --duration 0.08");
  EXPECT_EQ(r.code, 0) << r.output;
  fs::remove_all(dir);
}

TEST(Checkpoint, DamagedCheckpointsGiveAClearErrorNeverACrash) {
  const fs::path dir = freshDir("damaged");
  auto r = runCli("run spar-ice --out " + dir.string() + kCase + " --set duration=0.02 --checkpoint-every 0.01");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string good = fileText(dir / "checkpoint.bin");
  ASSERT_GT(good.size(), 1000u);
  auto tryResume = [&](const std::string& bytes, const std::string& expect) {
    std::ofstream(dir / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    const auto res = runCli("resume " + dir.string() + " -q");
    EXPECT_EQ(res.code, 3) << expect << ": " << res.output;
    EXPECT_NE(res.output.find(expect), std::string::npos) << res.output;
  };
  tryResume(good.substr(0, good.size() / 2), "truncated");
  tryResume(good.substr(0, 20), "truncated");
  tryResume("not a checkpoint at all", "bad magic");
  std::string flipped = good;
  flipped[flipped.size() - 100] ^= 0x55;
  tryResume(flipped, "corrupt");
  std::string version = good;
  version[13] = char(99);  // the format version follows the 13-byte magic
  tryResume(version, "format version 99");
  fs::remove(dir / "checkpoint.bin");
  tryResume("", "bad magic");
  fs::remove_all(dir);
}

// `resume DIR --stability`: the checkpointed state's limit, with and without its contacts; it writes
// nothing. The strip has broken a little by 0.1 s, so its bonded lattice's limit is the set-up one
// within 1 % (the stiffest mode is local), and the contacts can only lower it (K gains a positive part).
TEST(Checkpoint, StabilityReportOfACheckpointWritesNothing) {
  const fs::path d = freshDir("stability");
  auto r = runCli("run spar-ice --out " + d.string() + " --threads 1 --set domain-width=8 upstream-length=3 "
                  "ice-speed=2 initial-sheet=upstream output-interval=0.01 duration=0.1 --checkpoint-every 0.05");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::regex setup("stability limit is ([0-9.e+-]+) s");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, setup)) << r.output;
  const double atSetup = std::stod(m[1].str());
  const std::string csv = fileText(d / "timeseries.csv"), ckpt = fileText(d / "checkpoint.bin");
  r = runCli("resume " + d.string() + " --stability");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::regex line("bonds only: +limit ([0-9.e+-]+) s[^\\n]*\\n +bonds \\+ contacts: +limit ([0-9.e+-]+) s");
  ASSERT_TRUE(std::regex_search(r.output, m, line)) << r.output;
  const double bondsOnly = std::stod(m[1].str()), withContacts = std::stod(m[2].str());
  EXPECT_NEAR(bondsOnly, atSetup, 0.01 * atSetup);
  EXPECT_LE(withContacts, bondsOnly * (1 + 1e-3));
  EXPECT_EQ(fileText(d / "timeseries.csv"), csv);
  EXPECT_EQ(fileText(d / "checkpoint.bin"), ckpt);
  fs::remove_all(d);
}

// Every time-stepping scene runs in the one loop (runtime/stepped_scene.h), so each resumes bitwise: a
// run stopped half-way (its checkpoint at the end) and resumed to the full duration writes the
// uninterrupted run's time series byte for byte, and its summary line for line.
TEST(Checkpoint, EveryTimeSteppingSceneResumesBitwise) {
  struct Case {
    std::string scene, args;
    double half, whole;
  };
  const Case cases[] = {
      {"granular-bed", "--vtk-every 2 --set particles=300 output-interval=0.005", 0.01, 0.02},
      // the design's strip theory (no BEM solve): about two heave periods of 24 s
      {"free-decay", "--set floater=design dof=heave offset=2", 30.0, 60.0},
      // quasi-static lines: seconds; the half run measures no period yet (exit 4)
      {"mooring-surge-decay", "--set model=quasi-static output-interval=5", 250.0, 500.0},
      // lumped-mass lines under a ramped sinusoid, nodes on their own interval (not the samples')
      {"mooring", "--set moordyn=" + std::string(ICEBOND_TEST_DATA_DIR) + "/mooring/three_line_chain.dat "
                  "motion=sinusoid amplitude-surge=2 period-surge=10 phase-surge=30 ramp-time=2 output-interval=0.1 "
                  "node-interval=0.25",
       1.5, 3.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene);
    const fs::path whole = freshDir(c.scene + "_whole"), split = freshDir(c.scene + "_split");
    auto r = runCli("run " + c.scene + " --out " + whole.string() + " --threads 1 -q " + c.args +
                    " duration=" + std::to_string(c.whole));
    ASSERT_EQ(r.code, 0) << r.output;
    // (free-decay's first half may measure no period yet: exit 4, its outputs and checkpoint written)
    r = runCli("run " + c.scene + " --out " + split.string() + " --threads 1 -q " + c.args +
               " duration=" + std::to_string(c.half) + " --checkpoint-every " + std::to_string(c.half / 2));
    ASSERT_TRUE(r.code == 0 || r.code == 4) << r.output;
    ASSERT_TRUE(fs::exists(split / "checkpoint.bin"));
    r = runCli("resume " + split.string() + " --duration " + std::to_string(c.whole) + " -q");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(fileText(whole / "timeseries.csv"), fileText(split / "timeseries.csv"));
    if (fs::exists(whole / "summary.ini")) EXPECT_EQ(fileText(whole / "summary.ini"), fileText(split / "summary.ini"));
    for (const char* f : {"particles.pvd", "nodes.csv", "line_nodes_final.csv"})
      if (fs::exists(whole / f)) EXPECT_EQ(fileText(whole / f), fileText(split / f)) << f;
    fs::remove_all(whole);
    fs::remove_all(split);
  }
}

// A scene that ends on its own (impact: at separation) and was checkpointed at its end resumes to
// nothing more: no row is added after the separation.
TEST(Checkpoint, AFinishedImpactResumesToTheSameOutputs) {
  const fs::path d = freshDir("impact");
  auto r = runCli("run impact --out " + d.string() + " -q --checkpoint-every 0.001");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = fileText(d / "timeseries.csv"), summary = fileText(d / "summary.ini");
  r = runCli("resume " + d.string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(fileText(d / "timeseries.csv"), csv);
  EXPECT_EQ(fileText(d / "summary.ini"), summary);
  fs::remove_all(d);
}

// spar-ice with `args` (a --set list) run to `whole` seconds, and run to `half` with a checkpoint there
// then resumed to `whole`: the two write the same time series, break log, summary and final checkpoint,
// byte for byte.
static void expectSparIceResumesBitwise(const std::string& name, const std::string& args, double half, double whole) {
  const fs::path one = freshDir(name + "_whole"), split = freshDir(name + "_split");
  const std::string every = " --checkpoint-every " + std::to_string(half);
  auto r = runCli("run spar-ice --out " + one.string() + args + " --set duration=" + std::to_string(whole) + every);
  ASSERT_EQ(r.code, 0) << r.output;
  r = runCli("run spar-ice --out " + split.string() + args + " --set duration=" + std::to_string(half) + every);
  ASSERT_EQ(r.code, 0) << r.output;
  r = runCli("resume " + split.string() + " --duration " + std::to_string(whole) + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  // the checkpoint too: the state at the end, bonds and their constants rows included, is the same bytes
  for (const char* f : {"timeseries.csv", "broken_bonds.csv", "summary.ini", "checkpoint.bin"})
    EXPECT_EQ(fileText(one / f), fileText(split / f)) << f;
  fs::remove_all(one);
  fs::remove_all(split);
}

// The drift-speed ramp (ice-ramp-time) is a function of time alone: a run checkpointed half-way through
// its ramp resumes to the uninterrupted run's bytes.
TEST(Checkpoint, ResumedHalfWayThroughTheSpeedRampIsBitwise) {
  expectSparIceResumesBitwise("ramp", kCase + " ice-ramp-time=0.2", 0.1, 0.3);
}

// The beyond-sheet push (feed-push = sheet) keeps its sections, rest levels and drive speed in the
// checkpoint: a run checkpointed before a column is fed (2 m/s: one every 0.38 s) resumes to the
// uninterrupted run's bytes.
TEST(Checkpoint, ResumedWithTheBeyondSheetPushIsBitwise) {
  expectSparIceResumesBitwise("sheet", kCase + " feed-push=sheet", 0.2, 0.5);
}
