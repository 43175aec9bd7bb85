// Running a command from a test: its exit status, stdout and stderr, captured apart, so a
// test can parse stdout (JSON, beat lists) and check the error line on stderr on its own.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <string>

namespace dancenet::test {

struct CommandResult {
  int status = -1;  // the exit status; -1 when the command died of a signal
  std::string out;  // everything it wrote to stdout
  std::string err;  // everything it wrote to stderr
};

// For failure messages: `EXPECT_EQ(r.status, 0) << r;` shows the status and both streams.
inline std::ostream& operator<<(std::ostream& os, const CommandResult& r) {
  return os << "exit status " << r.status << "\n--- stdout:\n" << r.out << "--- stderr:\n" << r.err;
}

// Runs `command` with /bin/sh and waits for it. Stderr goes through a temporary file, so a
// command that fills one stream cannot block on the other; a command that redirects its
// own stderr (`... 2>&1`) keeps that. Throws std::runtime_error when no shell can start.
inline CommandResult run_command(const std::string& command) {
  std::string err_path = (std::filesystem::temp_directory_path() / "dancenet_stderr_XXXXXX").string();
  const int fd = ::mkstemp(err_path.data());
  if (fd < 0) throw std::runtime_error("cannot create a file for the stderr of: " + command);
  ::close(fd);
  CommandResult r;
  FILE* pipe = ::popen(("( " + command + " ) 2>'" + err_path + "'").c_str(), "r");
  if (!pipe) {
    std::remove(err_path.c_str());
    throw std::runtime_error("cannot run: " + command);
  }
  char buf[4096];
  while (const size_t n = std::fread(buf, 1, sizeof buf, pipe)) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path, std::ios::binary);
  r.err.assign(std::istreambuf_iterator<char>(err), {});
  std::remove(err_path.c_str());
  return r;
}

// Runs the dancenet program under test (DANCENET_BINARY, set by CMake for every test
// program) with `args`, a shell-quoted argument string: run_dancenet("info '" + path + "'").
inline CommandResult run_dancenet(const std::string& args) {
  return run_command(std::string(DANCENET_BINARY) + " " + args);
}

}  // namespace dancenet::test
