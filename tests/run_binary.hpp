// Runs the real `tethys` program (TETHYS_BINARY) for end-to-end tests: arguments without a shell,
// extra environment variables, a time limit, and how it ended (exit status, or the signal that
// killed it, or the time limit).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace tethys::testing {

struct BinaryRun {
  int exit_status{-1};   ///< exit status if it exited, else -1
  int signal{0};         ///< signal that ended it (0: none)
  bool timed_out{false}; ///< killed at the time limit
  std::string error;     ///< everything it wrote to standard error

  [[nodiscard]] bool exited() const { return exit_status >= 0 && signal == 0 && !timed_out; }
  /// Lines of standard error.
  [[nodiscard]] std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(error);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  /// How it ended, for failure messages.
  [[nodiscard]] std::string how() const {
    if (timed_out) return "killed at the time limit";
    if (signal) return "killed by signal " + std::to_string(signal);
    return "exit status " + std::to_string(exit_status);
  }
};

/// Runs TETHYS_BINARY with `args`, `environment` entries ("NAME=value") added, standard output
/// discarded, for at most `limit_seconds`.
inline BinaryRun run_binary(const std::vector<std::string>& args, const std::vector<std::string>& environment = {},
                            double limit_seconds = 60) {
  BinaryRun run;
  const std::filesystem::path error_file =
      std::filesystem::temp_directory_path() / ("tethys_run_binary_" + std::to_string(getpid()) + ".err");
  std::vector<std::string> argv_text{TETHYS_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) env_text.emplace_back(*e);
  env_text.insert(env_text.end(), environment.begin(), environment.end());
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, error_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    run.error = "posix_spawn failed";
    return run;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_seconds);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      run.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!run.timed_out) {
    if (WIFEXITED(status)) run.exit_status = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  }
  std::ifstream in(error_file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  run.error = text.str();
  std::filesystem::remove(error_file);
  return run;
}

/// The whole of a file as bytes ("" if it does not exist).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The data rows of a CSV file with one header line, each split at commas (no quoting: the
/// project's own CSV files).
inline std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace tethys::testing
