#include "lightlab/scene/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

namespace lightlab {
namespace {

[[noreturn]] void childMain(int out, const std::function<std::string()>& work) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::string result;
  try {
    result = work();
  } catch (...) {
    _exit(3);
  }
  const char* p = result.data();
  std::size_t left = result.size();
  while (left > 0) {
    const ssize_t n = ::write(out, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(4);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  _exit(0);
}

}  // namespace

ChildOutcome runInChild(const std::function<std::string()>& work, double seconds) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "cannot make a pipe");
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::system_error(error, std::generic_category(), "cannot start a child process");
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], work);
  }
  ::close(fds[1]);

  ChildOutcome outcome;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  bool timedOut = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) {
      timedOut = true;
      break;
    }
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(ms, 60'000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline is checked above
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // end of file: the child is done (or gone)
    outcome.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut) {
    outcome.status = ChildOutcome::Status::TimedOut;
    outcome.output.clear();
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    outcome.status = ChildOutcome::Status::Finished;
  } else {
    outcome.status = ChildOutcome::Status::Crashed;
    outcome.output.clear();
    outcome.why = WIFSIGNALED(status)
                      ? fmt::format("signal {}, {}", WTERMSIG(status), strsignal(WTERMSIG(status)))
                      : fmt::format("exit status {}", WEXITSTATUS(status));
  }
  return outcome;
}

}  // namespace lightlab
