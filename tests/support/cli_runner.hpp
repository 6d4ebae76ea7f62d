#pragma once
// Running the `arclmi` executable from a test, and scratch directories that are safe when CTest
// runs several tests of one binary in parallel (one per process).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace arclmi::testing {

struct CliResult {
  int exit_code;    ///< the process's exit status, -1 if it did not exit normally
  std::string out;  ///< stdout and stderr, interleaved
};

/// The whole file as bytes ("" if it cannot be read).
inline std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A path in single quotes for RunCli (the test paths hold no quote). Appended piecewise: GCC 12
/// warns falsely on "'" + s + "'" (-Wrestrict).
inline std::string Q(const std::filesystem::path& p) {
  std::string q(1, '\'');
  q += p.string();
  q += '\'';
  return q;
}

/// Runs `arclmi ARGS` (ARGS already shell-quoted where needed) and captures its output.
inline CliResult RunCli(const std::string& args) {
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("arclmi_cli_out_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd =
      std::string("'") + ARCLMI_CLI_PATH + "' " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(log);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, text};
}

/// A path `<tmp>/<prefix>_<pid>/<name>` that does not exist yet (its parent does).
inline std::filesystem::path FreshDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d.parent_path());
  return d;
}

}  // namespace arclmi::testing
