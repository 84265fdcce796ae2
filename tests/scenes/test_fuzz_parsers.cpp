// Seeded mutation fuzzing of every input parser (issue: "parsers that refuse damaged files"): the floater
// INI reader, --set values (Parameters), WAMIT .1, .3 and .hst, MoorDyn v2 and the OBJ/STL mesh reader get
// thousands of damaged copies of real inputs (bytes flipped, inserted or deleted, lines duplicated or
// dropped, the file cut, NULs, huge exponents, hex floats). Each must either parse or throw the
// parser's own error (ParameterError, WamitFormatError); any other exception, a crash or a hang fails.
// ICEBOND_FUZZ_ITERATIONS sets the mutations per parser (default 2000; `SANITIZE=1 scripts/test.sh`
// runs them under ASan and UBSan), ICEBOND_FUZZ_ONLY a comma-separated list of targets to run.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hydro/triangle_mesh.h"
#include "hydro/wamit_reader.h"
#include "common/validation.h"
#include "mooring/moordyn_reader.h"
#include "floater/floater.h"
#include "runtime/parameters.h"

using namespace icebond;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int iterations() {
  const char* e = std::getenv("ICEBOND_FUZZ_ITERATIONS");
  return e ? std::max(1, std::atoi(e)) : 2000;
}

// ICEBOND_FUZZ_ONLY=name[,name...] runs only those targets (the long local runs, one process each).
bool selected(const std::string& name) {
  const char* e = std::getenv("ICEBOND_FUZZ_ONLY");
  if (!e || !*e) return true;
  std::stringstream list(e);
  for (std::string item; std::getline(list, item, ',');)
    if (item == name) return true;
  return false;
}

std::string mutate(std::string s, std::mt19937_64& rng) {
  static const char* inserts[] = {"\0", "e999", "0x1p3", "nan", "-", "\n", "\r\n", "#", "=", "[", "]", ",", " ",
                                  "1e-400", "999999999999999999999", "..", "inf"};
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 7) {
      case 0: s[at] = char(rng() % 256); break;
      case 1: s.erase(at, 1 + rng() % 8); break;
      case 2: {
        const char* w = inserts[rng() % (sizeof(inserts) / sizeof(*inserts))];
        s.insert(at, std::string(w, w[0] ? std::strlen(w) : 1));
        break;
      }
      case 3: s.resize(at); break;  // cut short
      case 4: {  // duplicate a line
        const std::size_t b = s.rfind('\n', at), f = s.find('\n', at);
        const std::size_t lo = b == std::string::npos ? 0 : b + 1, hi = f == std::string::npos ? s.size() : f + 1;
        s.insert(lo, s.substr(lo, hi - lo));
        break;
      }
      case 5: {  // drop a line
        const std::size_t b = s.rfind('\n', at), f = s.find('\n', at);
        const std::size_t lo = b == std::string::npos ? 0 : b + 1, hi = f == std::string::npos ? s.size() : f + 1;
        s.erase(lo, hi - lo);
        break;
      }
      default: s.insert(at, 1, char('0' + rng() % 10)); break;
    }
  }
  return s;
}

// Runs `parse` on `iterations()` mutations of `seed` written to `file`; returns the executions.
long fuzz(const std::string& name, const std::string& seed, const fs::path& file,
          const std::function<void(const fs::path&)>& parse) {
  if (!selected(name)) return 0;
  std::mt19937_64 rng(std::hash<std::string>{}(name));
  const int n = iterations();
  long accepted = 0, refused = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const std::string text = mutate(seed, rng);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    try {
      parse(file);
      ++accepted;
    } catch (const ParameterError&) {
      ++refused;
    } catch (const hydro::WamitFormatError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << " mutation " << k << ": unexpected " << typeid(e).name() << ": " << e.what();
      std::ofstream(file.string() + ".failing", std::ios::binary) << text;
      return k;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[fuzz] " << name << ": " << n << " mutations in " << s << " s (" << accepted << " parsed, " << refused
            << " refused with the parser's error)\n";
  EXPECT_GT(refused, 0) << name << ": the mutations must damage something";
  return n;
}

// The lines of a WAMIT file whose first field (the period) is among its first `periods` distinct values
// and, when `headings` > 0, whose second field (the heading of a .3) is among its first `headings`: a
// short seed with the file's whole structure (several periods, the same pairs in each), so the same
// parser sees ten to fifty times more mutations per second than on the full file.
std::string firstPeriods(const std::string& text, int periods, int headings = 0) {
  std::istringstream in(text);
  std::vector<std::string> seenPeriods, seenHeadings;
  std::string line, kept;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string period, heading;
    fields >> period >> heading;
    const auto known = [](std::vector<std::string>& seen, const std::string& v, int limit) {
      if (std::find(seen.begin(), seen.end(), v) != seen.end()) return true;
      if (int(seen.size()) >= limit) return false;
      seen.push_back(v);
      return true;
    };
    if (!known(seenPeriods, period, periods)) continue;
    if (headings > 0 && !known(seenHeadings, heading, headings)) continue;
    kept += line + "\n";
  }
  return kept;
}

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("icebond_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const fs::path kFloaters = scenes::shippedFloaterDirectory();

}  // namespace

TEST(FuzzParsers, FloaterIni) {
  const fs::path d = scratch();
  fs::copy_file(kFloaters / "arctic_spar" / "arctic_spar_mooring.dat", d / "arctic_spar_mooring.dat",
                fs::copy_options::overwrite_existing);
  fuzz("floater-ini", slurp(kFloaters / "arctic_spar" / "arctic_spar.ini"), d / "f.ini",
       [](const fs::path& f) { scenes::readFloaterFile(f); });
  fuzz("floater-ini-oc3", slurp(kFloaters / "oc3_hywind" / "oc3_hywind.ini"), d / "g.ini",
       [](const fs::path& f) { scenes::readFloaterFile(f); });
}

TEST(FuzzParsers, SetValues) {
  if (!selected("set-values")) GTEST_SKIP() << "ICEBOND_FUZZ_ONLY leaves set-values out";
  std::mt19937_64 rng(7);
  const int n = iterations();
  long refused = 0;
  for (int k = 0; k < n; ++k) {
    scenes::Parameters p;
    p.real("speed", 0.5, "m/s", "a speed", 0.0, 10.0);
    p.integer("count", 3, "a count", 1, 100);
    p.text("mode", "a", "a mode", {"a", "b"});
    const char* keys[] = {"speed", "count", "mode"};
    const std::string key = keys[rng() % 3];
    try {
      p.set(key, mutate(key == "mode" ? "b" : "1.25e0", rng));
      (void)p.getText(key);
      if (key != "mode") (void)p.getReal(key);
    } catch (const ParameterError&) {
      ++refused;
    }
  }
  std::cout << "[fuzz] set-values: " << n << " mutations, " << refused << " refused\n";
  EXPECT_GT(refused, 0);
}

TEST(FuzzParsers, WamitRadiationAndHydrostatics) {
  const fs::path d = scratch();
  const fs::path oc3 = kFloaters / "oc3_hywind";
  fuzz("wamit-1", slurp(oc3 / "Spar.1"), d / "s.1", [](const fs::path& f) { hydro::readWamitRadiation(f); });
  fuzz("wamit-hst", slurp(oc3 / "Spar.hst"), d / "s.hst", [](const fs::path& f) { hydro::readWamitHydrostatics(f); });
  // .3: the first 4 periods' lines (888 of 22,200) keep the mutations fast
  const std::string x3 = firstPeriods(slurp(oc3 / "Spar.3"), 4);
  ASSERT_EQ(std::count(x3.begin(), x3.end(), '\n'), 888);
  fuzz("wamit-3", x3, d / "s.3", [](const fs::path& f) { hydro::readWamitExcitation(f); });
  // short seeds: A0, A-infinity and three periods of the .1; three periods and two headings of the .3
  const std::string x1Short = firstPeriods(slurp(oc3 / "Spar.1"), 5), x3Short = firstPeriods(x3, 3, 2);
  ASSERT_EQ(std::count(x1Short.begin(), x1Short.end(), '\n'), 5 * 10);  // 10 (i, j) pairs per period
  ASSERT_EQ(std::count(x3Short.begin(), x3Short.end(), '\n'), 3 * 2 * 6);
  fuzz("wamit-1-short", x1Short, d / "t.1", [](const fs::path& f) { hydro::readWamitRadiation(f); });
  fuzz("wamit-3-short", x3Short, d / "t.3", [](const fs::path& f) { hydro::readWamitExcitation(f); });
}

TEST(FuzzParsers, MoorDyn) {
  const fs::path d = scratch();
  fuzz("moordyn", slurp(kFloaters / "arctic_spar" / "arctic_spar_mooring.dat"), d / "m.dat",
       [](const fs::path& f) { mooring::readMoorDynFile(f); });
}

TEST(FuzzParsers, MeshObj) {
  const fs::path d = scratch();
  const std::string cube =
      "v 0 0 -1\nv 1 0 -1\nv 1 1 -1\nv 0 1 -1\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  fuzz("mesh-obj", cube, d / "c.obj", [](const fs::path& f) {
    const hydro::TriangleMesh m = hydro::readTriangleMesh(f);
    hydro::checkClosedMesh(m, "fuzz");
    hydro::meshHydrostatics(m);
  });
}
