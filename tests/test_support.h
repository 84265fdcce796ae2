#pragma once
// Helpers shared by the test programs.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

namespace icebond::testing {

// A file's whole content, bytes as they are ("" when it cannot be read).
inline std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Small systems run on one thread inside a test (a parallel region costs more than the work, far
// more on a shared machine); the previous thread count is restored at scope exit.
struct OneThread {
#ifdef ICEBOND_HAVE_OPENMP
  int previous = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(previous); }
#else
  OneThread() {}  // user-provided: a guard object is not an "unused variable"
#endif
};

#ifdef ICEBOND_CLI_PATH
// Runs the icebond CLI with `args`; returns its exit code and its stdout + stderr.
struct CliResult {
  int code;
  std::string output;
};
// A whole shell command line (for wrappers such as timeout), with its output.
inline CliResult runCliShell(const std::string& commandLine) {
  const std::string cmd = commandLine + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
inline CliResult runCli(const std::string& args) { return runCliShell(std::string(ICEBOND_CLI_PATH) + " " + args); }
#endif

}  // namespace icebond::testing
