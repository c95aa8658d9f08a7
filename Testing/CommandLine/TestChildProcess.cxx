// SPDX-License-Identifier: BSD-3-Clause
// The child process the command line reads its input in (Apps/ChildProcess.h): what the work
// returns comes back whole, what it throws comes back as its message, and a child that dies or
// runs past its CPU time is an error in the parent, not a crash or a hang of it.
#include "ChildProcess.h"

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>
#include <string>
#include <unistd.h>

using globalcube::cli::ChildProcessDied;
using globalcube::cli::ChildProcessFailed;
using globalcube::cli::RunInChildProcess;

TEST(ChildProcess, ResultComesBackWhole)
{
  // Larger than a pipe's buffer, with every byte value (a .vti's raw appended data).
  std::string expected(3 << 20, '\0');
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    expected[i] = static_cast<char>(i * 7919 % 256);
  }
  EXPECT_EQ(RunInChildProcess([&expected]() { return expected; }), expected);
  EXPECT_EQ(RunInChildProcess([]() { return std::string(); }), "");
}

TEST(ChildProcess, ExceptionComesBackAsItsMessage)
{
  try
  {
    RunInChildProcess([]() -> std::string { throw std::runtime_error("cannot read 'x.vti'"); });
    FAIL() << "no exception";
  }
  catch (const ChildProcessFailed& error)
  {
    EXPECT_STREQ(error.what(), "cannot read 'x.vti'");
  }
}

TEST(ChildProcess, CrashIsAnErrorHere)
{
  try
  {
    RunInChildProcess(
      []() -> std::string
      {
        std::raise(SIGSEGV);
        return "unreachable";
      });
    FAIL() << "no exception";
  }
  catch (const ChildProcessDied& error)
  {
    EXPECT_NE(std::string(error.what()).find("killed by signal 11"), std::string::npos)
      << error.what();
  }
  // The parent goes on: the next child works.
  EXPECT_EQ(RunInChildProcess([]() { return std::string("after"); }), "after");
}

TEST(ChildProcess, ExitWithoutResultIsAnError)
{
  try
  {
    RunInChildProcess([]() -> std::string { ::_exit(3); });
    FAIL() << "no exception";
  }
  catch (const ChildProcessDied& error)
  {
    EXPECT_STREQ(error.what(), "exited with status 3 before its result");
    EXPECT_EQ(error.Signal, 0);
  }
}

TEST(ChildProcess, WorkPastItsCpuTimeIsStopped)
{
  try
  {
    RunInChildProcess(
      []() -> std::string
      {
        for (volatile unsigned long spin = 0;; spin = spin + 1)
        {
        }
      },
      1.0);
    FAIL() << "no exception";
  }
  catch (const ChildProcessDied& error)
  {
    EXPECT_EQ(error.Signal, SIGXCPU) << error.what();
  }
}
