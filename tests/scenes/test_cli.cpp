// The icebond CLI: versions, outputs of a run, and clear errors with a non-zero exit on bad input.
#include <gtest/gtest.h>

#include "runtime/output.h"
#include "tests/test_support.h"

#include <algorithm>
#include <cstdlib>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;

namespace {
using icebond::testing::CliResult;
CliResult cli(const std::string& args) { return icebond::testing::runCli(args); }
fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("icebond_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}
}  // namespace

TEST(Cli, VersionNamesBulletAndDoublePrecision) {
  const CliResult r = cli("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("IceBond"), std::string::npos);
  EXPECT_NE(r.output.find("double precision"), std::string::npos) << r.output;
}

// issue 28 item 7: more threads than the hardware has are warned about, and the run still works
TEST(Cli, MoreThreadsThanTheMachineHasIsWarned) {
  const fs::path out = tempDir("threads");
  const std::string many = std::to_string(2 * std::max(1u, std::thread::hardware_concurrency()));
  const CliResult r = cli("run impact -q --threads " + many + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: --threads " + many + " is more than this machine's"), std::string::npos) << r.output;
  const CliResult ok = cli("run impact -q --threads 1 --overwrite --out " + out.string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_EQ(ok.output.find("warning: --threads"), std::string::npos) << ok.output;
  fs::remove_all(out);
}

TEST(Cli, HelpOnEverySubcommand) {
  EXPECT_EQ(cli("--help").code, 0);
  EXPECT_EQ(cli("run --help").code, 0);
  EXPECT_EQ(cli("bench --help").code, 0);
  const CliResult r = cli("run impact --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("restitution"), std::string::npos);
}

TEST(Cli, RunWritesTimeSeriesSceneIniAndVtk) {
  const fs::path out = tempDir("run");
  const CliResult r = cli("run granular-bed --out " + out.string() +
                       " --set particles=300 --set duration=0.01 --set output-interval=0.005 --vtk-every 1 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "particles_000002.vtu"));
  std::ifstream ini(out / "scene.ini");
  std::stringstream s;
  s << ini.rdbuf();
  EXPECT_NE(s.str().find("particles = 300"), std::string::npos);
  // scene.ini repeats the run
  const fs::path again = tempDir("again");
  EXPECT_EQ(cli("run granular-bed --out " + again.string() + " --config " + (out / "scene.ini").string() + " -q").code, 0);
  std::ifstream a(out / "timeseries.csv"), b(again / "timeseries.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(Cli, BadInputGivesClearErrorAndNonZeroExit) {
  const fs::path out = tempDir("bad");
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"run impact --out " + out.string() + " --set radius=-0.1", "'radius' = -0.1"},
      {"run impact --out " + out.string() + " --set dt=0", "'dt' = 0"},
      {"run impact --out " + out.string() + " --set dt=-1e-5", "'dt'"},
      {"run no-such-scene --out " + out.string(), "unknown scene 'no-such-scene'"},
      {"run impact --out " + out.string() + " --set radius", "malformed --set 'radius'"},
      {"run impact --out " + out.string() + " --set colour=blue", "unknown parameter 'colour'"},
      {"run impact --out " + out.string() + " --set speed=fast", "'speed' = 'fast' is not a finite decimal number"},
      // a hex float, an overflow, a directory as --config, a run of no step
      {"run impact --out " + out.string() + " --set speed=0x1p-1", "'speed' = '0x1p-1' is not a finite decimal number"},
      {"run impact --out " + out.string() + " --set speed=1e400", "'speed' = '1e400' is out of the range of a double"},
      {"run impact --out " + out.string() + " --config " + fs::temp_directory_path().string(), "is a directory"},
      {"run free-decay --out " + out.string() + " --set duration=0.001", "the run would take no step"},
      // dt far above the scene's advice, and a run that would never end
      {"run impact --out " + out.string() + " --set dt=5e-3", "'dt' = 0.005 s is too large for this contact"},
      {"run impact --out " + out.string() + " --set speed=1e-9", "at 'speed' = 1e-09 m/s: raise speed or dt"},
      // a derived quantity out of range names the key the user set (issue 28 item 9): a soft modulus
      // makes the Hertz contact, not the approach, too long
      {"run impact --out " + out.string() + " --set ice-youngs-modulus=1", "with 'ice-youngs-modulus' = 1 Pa: raise the modulus or dt"},
      // a restitution at which the contact would not end is refused up front (issue 28 item 10)
      {"run impact --out " + out.string() + " --set ice-restitution=1e-6", "'ice-restitution' = 1e-6 - is out of range: allowed [0.002, 1]"},
      {"run spar-ice --out " + out.string() + " --set ice-restitution=0.001", "'ice-restitution' = 0.001"},
      // a message in the user's words: the CLI key, not the struct field (was 'fairleadZ [m]')
      {"run mooring-static --out " + out.string() + " --set fairlead-z=-400", "parameter 'fairlead-z' = -400"},
      // free-decay dt against the model's shortest natural period (OC3-Hywind's yaw, 8.2 s)
      {"run free-decay --out " + out.string() + " --set dt=0.9 --set sample-interval=0.9 --set floater=" + std::string(ICEBOND_TEST_DATA_DIR) +
           "/../../floaters/oc3_hywind/oc3_hywind.ini",
       "(fewer than 10 steps)"},
      // granular-bed dt far above the particle advice (20 x the Rayleigh-based step)
      {"run granular-bed --out " + out.string() + " --set particles=300 --set dt=2e-3", "the contacts would blow up"},
      // four-point-bending and spar-ice dt above the lattice's computed stability limit
      {"run four-point-bending --out " + out.string() + " --set dt=1", "the run would blow up; use dt < 9.6"},
      // a run of more steps than any machine finishes (2e10)
      {"run granular-bed --out " + out.string() + " --set duration=1e6", "would take 2e+10 steps; allowed at most 1e+09"},
      // spar-ice dt above the lattice's computed stability limit
      {"run spar-ice --out " + out.string() + " --set dt=1e-3 --set domain-width=8 --set upstream-length=3",
       "the run would blow up"},
      // a given dt and a dt-fraction (which only shapes the derived dt); a fraction beyond its range
      {"run spar-ice --out " + out.string() + " --set dt=1e-5 --set dt-fraction=0.25",
       "'dt-fraction' = 0.25 applies to the derived step only, but 'dt' = 1e-05 s is given"},
      {"run spar-ice --out " + out.string() + " --set dt-fraction=1", "'dt-fraction' = 1 - is out of range: allowed (0, 0.95]"},
      // the outputs' size checked against the disk before the first row (4e8 rows, about 600 GB; 8e8 steps)
      {"run spar-ice --out " + out.string() + " --set duration=4e4 --set output-interval=1e-4 --set domain-width=8 "
       "--set upstream-length=3", "GB free under"},
      // a thickness below the calibration beam's range, named as the user's key
      {"run spar-ice --out " + out.string() + " --set ice-thickness=0.01", "'ice-thickness' = 0.01 m is out of range"},
      // memory checked before the allocation (5.4e7 particles, 52 GB)
      {"run spar-ice --out " + out.string() + " --set domain-width=1e5", "of memory available"},
      {"run impact --out " + out.string() + " --config /no/such/file.ini", "cannot read config file"},
      {"run impact --out " + out.string() + " --set mode=cube", "not one of"},
      {"run impact", "--out"},
      {"bench no-such-bench", "unknown benchmark"},
      {"frobnicate", "unknown command"},
  };
  for (const auto& c : cases) {
    fs::remove_all(out);  // (some refusals come after the folder is written: issue 28 item 6)
    const CliResult r = cli(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  fs::remove_all(out);
}

// A run that cannot measure what its summary reports says so and exits non-zero (4), outputs kept.
TEST(Cli, RunThatCannotMeasureItsResultFails) {
  const fs::path out = tempDir("unmeasured");
  const CliResult r = cli("run free-decay --set dof=heave --set duration=20 --out " + out.string());
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("no period or damping ratio measured"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  const auto kv = icebond::scenes::readKeyValues(out / "summary.ini");
  EXPECT_EQ(kv.at("period_s"), "not measured");
  fs::remove_all(out);
}

// A reused --out directory loses the earlier run's snapshots (with a note), and scene.ini records the
// run's command-line options; --vtk-every on a scene without snapshots warns.
// A folder that holds a run is refused (exit 2, naming resume and --overwrite), with the old run untouched;
// --overwrite replaces it, leaving none of its files (snapshots, the broken-bond log of another scene) beside
// the new run's.
TEST(Cli, ReusedOutputDirectoryAndOptionsAreHandledOpenly) {
  const fs::path out = tempDir("reused");
  ASSERT_EQ(cli("run spar-ice -q --threads 1 --set domain-width=8 upstream-length=3 duration=0.01 --vtk-every 1 --out " +
                out.string()).code, 0);
  ASSERT_TRUE(fs::exists(out / "scene.pvd"));
  ASSERT_TRUE(fs::exists(out / "broken_bonds.csv"));
  const auto before = fs::last_write_time(out / "scene.ini");
  CliResult r = cli("run impact --vtk-every 50 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("icebond resume"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(out / "scene.ini"), before);
  EXPECT_TRUE(fs::exists(out / "scene.pvd"));
  r = cli("run free-decay --set duration=50 --vtk-every 5 --threads 1 --overwrite --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "scene.pvd"));
  EXPECT_FALSE(fs::exists(out / "broken_bonds.csv")) << "the earlier run's break log beside the new run";
  EXPECT_NE(r.output.find("--overwrite: removed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--vtk-every 5 has no effect"), std::string::npos) << r.output;
  std::ifstream ini(out / "scene.ini");
  std::stringstream text;
  text << ini.rdbuf();
  EXPECT_NE(text.str().find("--vtk-every 5 --threads 1"), std::string::npos);
  fs::remove_all(out);
}

// SIGINT during a scene's time loop (free-decay of the built-in design: no BEM solve first, so the signal
// arrives while it steps): the step finishes, the CSV ends on a complete row, summary.ini covers the time
// simulated and claims no period, and the exit code is 130.
TEST(Cli, SigintStopsAPlainSceneWithCompleteOutputs) {
  const fs::path out = tempDir("sigint");
  const CliResult r = icebond::testing::runCliShell("timeout --preserve-status -s INT 2 " + std::string(ICEBOND_CLI_PATH) +
                                                    " run free-decay --set floater=design duration=1e5 --out " + out.string());
  EXPECT_EQ(r.code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted (SIGINT)"), std::string::npos) << r.output;
  const auto kv = icebond::scenes::readKeyValues(out / "summary.ini");
  ASSERT_TRUE(kv.count("simulated_s")) << r.output;
  const double simulated = std::stod(kv.at("simulated_s"));
  EXPECT_GT(simulated, 0.0);
  EXPECT_LT(simulated, 1e5);
  EXPECT_EQ(kv.count("period_s"), 0u) << "an interrupted decay measures nothing";
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin")) << "the one loop checkpoints on SIGINT";
  std::ifstream csv(out / "timeseries.csv", std::ios::binary);
  std::stringstream text;
  text << csv.rdbuf();
  const std::string s = text.str();
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.back(), '\n') << "the last row is complete";
  fs::remove_all(out);
}

// The impact CSV's slip column is the contact point's velocity, v - w_y R on the plane: a sphere that
// leaves a high-friction plane rolling has almost none of its 0.5 m/s tangential speed as slip (the
// old column, v + w R, read about twice the speed there).
TEST(Cli, ImpactSlipColumnIsTheContactPointVelocity) {
  const fs::path out = tempDir("slip");
  const CliResult r = cli("run impact --set mode=sphere-plane --set tangential-speed=0.5 --set ice-friction=10 "
                          "--set plane-friction=10 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream csv(out / "timeseries.csv");
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_NE(header.find("contact_slip_velocity_m_per_s"), std::string::npos) << header;
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  const double slip = std::stod(last.substr(last.rfind(',') + 1));
  EXPECT_LT(std::abs(slip), 0.1 * 0.5) << last;
  fs::remove_all(out);
}

TEST(Cli, MalformedConfigNamesTheLine) {
  const fs::path dir = tempDir("cfg");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "bad.ini");
    f << "# comment\nradius = 0.3\nthis line has no equals sign\n";
  }
  const CliResult r = cli("run impact --out " + (dir / "o").string() + " --config " + (dir / "bad.ini").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("bad.ini:3"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(Cli, NonFiniteRunStopsWithDiagnosticAndKeepsOutputs) {
  // dt = 1.5e-3 s is 7.6 x the advised step (refused only above 10 x): warned, and the Hertz contacts blow up
  const fs::path out = tempDir("nan");
  const CliResult r = cli("run granular-bed --out " + out.string() +
                       " --set particles=300 --set dt=1.5e-3 --set duration=20 --set output-interval=0.05 -q");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("simulation became"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: dt"), std::string::npos) << "the time-step advice should have warned";
  std::ifstream csv(out / "timeseries.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_GE(rows, 2) << "header and the samples before the blow-up are kept";
  fs::remove_all(out);
}

TEST(Cli, BenchPrintsParticleStepsPerSecondLast) {
  const CliResult r = cli("bench granular-bed --particles 1200 --steps 20 --threads 1");
  ASSERT_EQ(r.code, 0) << r.output;
  std::string last = r.output.substr(0, r.output.find_last_not_of("\n") + 1);
  last = last.substr(last.find_last_of('\n') + 1);
  EXPECT_EQ(last.rfind("particle_steps_per_s=", 0), 0u) << last;
}

// --config files follow the rules of the floater files: inline comments, each key once, no [sections]; and
// --set twice for one key is an error, not a silent override.
TEST(Cli, ConfigFilesAndSetFollowOneRule) {
  const fs::path out = tempDir("config");
  fs::create_directories(out);
  auto config = [&](const std::string& text) {
    std::ofstream(out / "c.ini", std::ios::trunc) << text;
    return cli("run impact -q --config " + (out / "c.ini").string() + " --out " + (out / "run").string());
  };
  CliResult r = config("speed = 0.5   # an inline comment\n");
  EXPECT_EQ(r.code, 0) << r.output;
  fs::remove_all(out / "run");
  r = config("speed = 0.5\nspeed = 0.7\n");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'speed' is given twice (first on line 1)"), std::string::npos) << r.output;
  r = config("[impact]\nspeed = 0.5\n");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("[sections]"), std::string::npos) << r.output;
  r = cli("run impact -q --set speed=0.5 --set speed=0.7 --out " + (out / "run2").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'speed' is set twice"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "run2"));
  fs::remove_all(out);
}

// Every input is checked before the output folder is created or written (issue 28 item 6): a domain too
// narrow, a floater file that does not exist, a MoorDyn file with an error, each exits 2 and leaves no
// folder; and over an earlier run with --overwrite, a refused input removes nothing of it.
TEST(Cli, BadInputLeavesNoOutputFolder) {
  const fs::path bad = tempDir("bad_input");
  fs::create_directories(bad);
  std::ofstream(bad / "broken.dat") << "MoorDyn v2\n---------------------- LINE TYPES ----\nnot a table\n";
  const std::string cases[] = {
      "run spar-ice --set domain-width=0.5",
      "run free-decay --set floater=" + (bad / "no_such_floater.ini").string(),
      "run mooring --set moordyn=" + (bad / "broken.dat").string(),
  };
  int k = 0;
  for (const std::string& c : cases) {
    const fs::path out = bad / ("out" + std::to_string(k++));
    const CliResult r = cli(c + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << c << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c << ": the refused run wrote " << out;
  }
  // an earlier run, then a refused one over it with --overwrite: the earlier run stays whole
  const fs::path run = bad / "earlier";
  ASSERT_EQ(cli("run impact -q --out " + run.string()).code, 0);
  const std::string before = icebond::testing::fileText(run / "timeseries.csv");
  const CliResult r = cli("run impact -q --overwrite --set dt=1e-3 --out " + run.string());  // refused in build()
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(icebond::testing::fileText(run / "timeseries.csv"), before);
  EXPECT_TRUE(fs::exists(run / "summary.ini"));
  fs::remove_all(bad);
}

// A thread the system refuses (issue 28 item 7): under a process limit of 2 (as an unprivileged user:
// root is exempt), --threads 8 stops before any output with a message naming 'threads' and the limit,
// exit 2, where the OpenMP runtime would abort the process mid-run.
TEST(Cli, ThreadsTheSystemRefusesAreNamedBeforeAnyOutput) {
  if (::geteuid() != 0 || std::system("command -v setpriv >/dev/null 2>&1 && command -v prlimit >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "needs root, setpriv and prlimit to run as an unprivileged user under a process limit";
  const fs::path out = tempDir("thread_limit");
  fs::create_directories(out.parent_path());
  const CliResult r = icebond::testing::runCliShell(
      "prlimit --nproc=2:2 setpriv --reuid=65534 --regid=65534 --clear-groups " + std::string(ICEBOND_CLI_PATH) +
      " run impact --threads 8 -q --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("parameter 'threads' = 8: the system refused to create thread"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ulimit -u"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
}
