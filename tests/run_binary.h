#pragma once

// Runs the stereotrack binary for end-to-end tests, capturing its exit code, stdout and stderr.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace stereotrack {

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

// Any command line, as a shell reads it.
inline RunResult RunCommand(const std::string& command_line) {
  const std::string err_path =
      (std::filesystem::temp_directory_path() / ("stereotrack_err_" + std::to_string(::getpid())))
          .string();
  const std::string command = command_line + " 2>" + err_path;
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  result.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_path);
  return result;
}

// `env` (e.g. "DISPLAY= ") goes before the command, as a shell reads it.
inline RunResult RunStereotrack(const std::string& args, const std::string& env = "") {
  return RunCommand(env + STEREOTRACK_BINARY + " " + args);
}

// A run in the background (for signals and live outputs): stdout and stderr go to files.
struct StartedRun {
  pid_t pid = -1;
  std::string out_path;
  std::string err_path;
};

// Starts `program args` with its output in folder/NAME.out and folder/NAME.err (NAME: the
// program's file name).
inline StartedRun StartProgram(const std::string& program,
                               const std::string& args,
                               const std::string& folder) {
  StartedRun run;
  const std::string name = std::filesystem::path(program).filename().string();
  run.out_path = folder + "/" + name + ".out";
  run.err_path = folder + "/" + name + ".err";
  // exec, so that the pid is the program's own and signals reach it.
  const std::string command =
      "exec " + program + " " + args + " >" + run.out_path + " 2>" + run.err_path;
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  if (posix_spawn(&run.pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) {
    run.pid = -1;
  }
  return run;
}

inline StartedRun StartStereotrack(const std::string& args, const std::string& folder) {
  return StartProgram(STEREOTRACK_BINARY, args, folder);
}

// Waits for a started run; exit_code is -1 unless it exited (rather than being killed).
inline RunResult WaitStereotrack(const StartedRun& run) {
  RunResult result;
  int status = 0;
  if (run.pid < 0 || waitpid(run.pid, &status, 0) != run.pid) return result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream out(run.out_path);
  result.out.assign(std::istreambuf_iterator<char>(out), std::istreambuf_iterator<char>());
  std::ifstream err(run.err_path);
  result.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  return result;
}

}  // namespace stereotrack
