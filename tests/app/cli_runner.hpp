#pragma once
// Running the acyclic CLI (or any shell command) from a test: exit code and captured output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace acyclic::test {

struct ShellRun {
  int code = -1;    ///< exit code (WEXITSTATUS)
  std::string out;  ///< what the command wrote to its stdout
};

/// Runs `command` through /bin/sh (popen) and waits for it.
inline ShellRun runShell(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command.c_str(), "r"), pclose);
  ShellRun r;
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p.get())) r.out += buf.data();
  const int status = pclose(p.release());
  r.code = WEXITSTATUS(status);
  return r;
}

/// The acyclic CLI (ACYCLIC_CLI_PATH) with `args`, its stderr merged into the output.
inline ShellRun runCli(const std::string& args) {
  return runShell(std::string(ACYCLIC_CLI_PATH) + " " + args + " 2>&1");
}

}  // namespace acyclic::test
