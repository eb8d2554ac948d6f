// Runs the real lightlab binary (path from CMake; LIGHTLAB_CLI_BINARY in the environment runs
// another, e.g. an older build, to see a new test fail there) in tests/cli/data or another
// directory, capturing its exit status, stdout and stderr (on a pipe, or on a pseudo-terminal
// to see what a user's terminal gets) — shared by the end-to-end tests.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct Outcome {
  int status = -1;  ///< exit status, or -1 if the process did not exit normally
  std::string out, err;
  double seconds = 0;  ///< wall-clock time from the spawn to the exit
};

struct RunOptions {
  std::string cwd = LIGHTLAB_CLI_DATA_DIR;  ///< the working directory
  bool stderrOnTerminal = false;            ///< stderr a pseudo-terminal (isatty), not a pipe
};

// posix_spawn with stdout and stderr on pipes (or stderr on a pseudo-terminal), read together
// with poll() so that neither can fill up and stall the child.
Outcome lightlab(std::vector<std::string> args, const RunOptions& options = {}) {
  const char* other = std::getenv("LIGHTLAB_CLI_BINARY");
  std::string binary = other != nullptr && *other != 0 ? other : LIGHTLAB_BINARY;
  std::vector<char*> argv{binary.data()};
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // [0] is ours to read, [1] the child's to write.
  int outPipe[2], errPipe[2];
  if (pipe(outPipe) != 0) return {};
  if (options.stderrOnTerminal ? openpty(&errPipe[0], &errPipe[1], nullptr, nullptr, nullptr) != 0
                               : pipe(errPipe) != 0) {
    return {};
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, options.cwd.c_str());
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
  for (const int fd : {outPipe[0], outPipe[1], errPipe[0], errPipe[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(outPipe[1]);
  close(errPipe[1]);

  Outcome run;
  std::array<pollfd, 2> fds{{{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}}};
  std::array<std::string*, 2> sinks{&run.out, &run.err};
  for (int open = 2; open > 0;) {
    if (poll(fds.data(), fds.size(), -1) < 0) break;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else {  // end of file; a pseudo-terminal says EIO once the child has closed it
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  int wstatus = 0;
  if (spawned == 0 && waitpid(pid, &wstatus, 0) == pid && WIFEXITED(wstatus)) {
    run.status = WEXITSTATUS(wstatus);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace
