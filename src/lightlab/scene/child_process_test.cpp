#include "lightlab/scene/child_process.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TEST(ChildProcess, HandsBackWhatTheWorkReturnsHoweverLong) {
  const std::string big(10u << 20, 'x');  // far beyond a pipe's buffer
  const ChildOutcome r = runInChild([&] { return big + "end"; }, 30.0);
  EXPECT_EQ(r.status, ChildOutcome::Status::Finished);
  EXPECT_EQ(r.output.size(), big.size() + 3);
  EXPECT_EQ(r.output.substr(r.output.size() - 3), "end");
}

TEST(ChildProcess, WorkStillRunningAtTheLimitIsKilled) {
  const auto start = std::chrono::steady_clock::now();
  const ChildOutcome r = runInChild(
      [] {
        std::this_thread::sleep_for(std::chrono::seconds(30));
        return std::string("late");
      },
      0.2);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, ChildOutcome::Status::TimedOut);
  EXPECT_TRUE(r.output.empty());
  EXPECT_GE(seconds, 0.2);
  EXPECT_LT(seconds, 5.0);
}

TEST(ChildProcess, ACrashIsReportedNotInherited) {
  const ChildOutcome killed = runInChild(
      [] {
        raise(SIGKILL);
        return std::string();
      },
      30.0);
  EXPECT_EQ(killed.status, ChildOutcome::Status::Crashed);
  EXPECT_EQ(killed.why, "signal 9, Killed");
  const ChildOutcome threw = runInChild([]() -> std::string { throw 1; }, 30.0);
  EXPECT_EQ(threw.status, ChildOutcome::Status::Crashed);
  EXPECT_EQ(threw.why, "exit status 3");
}

}  // namespace
}  // namespace lightlab
