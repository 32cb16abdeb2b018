// SPDX-License-Identifier: MIT
/// \file
/// \brief The deposit PNG of `capillary repose --out DIR`: finds render_deposit.py and runs it
///        as `python3 SCRIPT DIR --title TEXT`, an argument vector (no shell, so a directory
///        name with spaces or quotes is passed as it is).
///
/// The script is looked up, in order, at
///   1. $CAPILLARY_RENDER_SCRIPT (a path),
///   2. <directory of the executable>/render_deposit.py (the build tree: CMake copies it there),
///   3. <directory of the executable>/../share/capillary/render_deposit.py (`cmake --install`),
/// so that an installed `capillary` finds the copy installed beside it, and no path of the
/// build machine is compiled in. The interpreter is $CAPILLARY_PYTHON if set; else the script
/// is run itself when it is executable (its `#!/usr/bin/python3`: Debian's Python, whose
/// python3-matplotlib it needs, also when another python3 comes first in PATH), else
/// `python3` from PATH runs it.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#  include <fcntl.h>
#  include <spawn.h>
#  include <sys/wait.h>
#  include <unistd.h>
extern char** environ;
#endif

namespace capillary_cli {

/// The directory of the running executable ("" if it cannot be told: not Linux).
inline std::filesystem::path executable_directory() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

/// The places looked at for render_deposit.py, in order (see the file comment).
inline std::vector<std::filesystem::path> render_script_candidates() {
  std::vector<std::filesystem::path> c;
  if (const char* e = std::getenv("CAPILLARY_RENDER_SCRIPT"); e != nullptr && *e != '\0') return {e};
  const std::filesystem::path dir = executable_directory();
  if (!dir.empty()) {
    c.push_back(dir / "render_deposit.py");
    c.push_back(dir.parent_path() / "share" / "capillary" / "render_deposit.py");
  }
  return c;
}

/// The first candidate that exists, or "".
inline std::string find_render_script() {
  for (const std::filesystem::path& p : render_script_candidates()) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

/// Whether the file may be executed by this process.
inline bool is_executable(const std::string& path) {
#if defined(__unix__) || defined(__APPLE__)
  return ::access(path.c_str(), X_OK) == 0;
#else
  (void)path;
  return false;
#endif
}

/// Runs `argv` (argv[0] looked up in PATH) with stdout sent to /dev/null, stderr passed on;
/// returns {true, ""} on exit status 0, else {false, why}.
inline std::pair<bool, std::string> run_program(const std::vector<std::string>& argv) {
#if defined(__unix__) || defined(__APPLE__)
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return {false, "cannot run " + argv[0] + ": " + std::strerror(rc)};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return {false, "waitpid failed: " + std::string(std::strerror(errno))};
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {true, {}};
  if (WIFEXITED(status)) {
    // posix_spawnp may report a missing interpreter as the child's exit 127
    return {false, argv[0] + " exited with status " + std::to_string(WEXITSTATUS(status))};
  }
  return {false, argv[0] + " was killed by signal " + std::to_string(WTERMSIG(status))};
#else
  (void)argv;
  return {false, "running the renderer is implemented for POSIX systems only"};
#endif
}

/// Draws DIR/deposit.png. Returns {true, ""} or {false, a one-line reason with what to do}.
inline std::pair<bool, std::string> render_deposit(const std::string& dir, const std::string& title) {
  const std::string script = find_render_script();
  if (script.empty()) {
    std::string looked;
    for (const std::filesystem::path& p : render_script_candidates()) looked += (looked.empty() ? "" : ", ") + p.string();
    return {false, "no PNG: render_deposit.py not found (looked at " + (looked.empty() ? std::string("nothing") : looked) +
                       "); set CAPILLARY_RENDER_SCRIPT to scripts/render_deposit.py of the source tree, or give --no-render"};
  }
  const char* py = std::getenv("CAPILLARY_PYTHON");
  std::vector<std::string> argv{script, dir, "--title", title};
  if (py != nullptr && *py != '\0') argv.insert(argv.begin(), py);
  else if (!is_executable(script)) argv.insert(argv.begin(), "python3");
  auto [ok, why] = run_program(argv);
  if (ok) return {true, {}};
  return {false, "no PNG: " + why + " (" + script +
                     " needs Python 3 with matplotlib, Debian: python3-matplotlib; CAPILLARY_PYTHON names the "
                     "interpreter)"};
}

}  // namespace capillary_cli
