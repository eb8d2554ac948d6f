// Work in a child process, with a time limit: for code that may hang or crash on hostile input
// and cannot be stopped from outside (Assimp's readers). The child is a fork of the caller; it
// hands back one string over a pipe. In: the work and a limit in seconds. Out: what it returned,
// or how it ended (timed out, crashed).
// Private to scene/ (not installed).
#pragma once

#include <functional>
#include <string>

namespace lightlab {

struct ChildOutcome {
  enum class Status {
    Finished,  ///< the work returned; `output` holds what it returned
    TimedOut,  ///< still running at the limit: killed (SIGKILL)
    Crashed,   ///< ended by a signal, or exited without finishing; `why` says how
  };
  Status status = Status::Crashed;
  std::string output;
  std::string why;  ///< e.g. "signal 11, Segmentation fault", "exit status 3"
};

/// Runs work() in a child process made with fork() and returns the string it returns, waiting
/// at most `seconds` (> 0) for it. The child exits with _exit (no atexit handlers, no stdio
/// flush) and dies with the caller (PR_SET_PDEATHSIG). work must not throw (a throw ends the
/// child: Crashed). Only the calling thread exists in the child, so work must not wait for
/// another thread's lock. Throws std::system_error when no pipe or child can be made.
ChildOutcome runInChild(const std::function<std::string()>& work, double seconds);

}  // namespace lightlab
