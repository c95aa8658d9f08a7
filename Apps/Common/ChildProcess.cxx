// SPDX-License-Identifier: BSD-3-Clause
#include "ChildProcess.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#ifndef _WIN32
#include <csignal>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#endif

namespace globalcube
{
namespace cli
{
#ifdef _WIN32
std::string RunInChildProcess(const std::function<std::string()>& work, double)
{
  try
  {
    return work();
  }
  catch (const std::exception& error)
  {
    throw ChildProcessFailed(error.what());
  }
}
#else
namespace
{
/// The message from child to parent: a tag, the payload's length (8 bytes), the payload.
constexpr char ResultTag = 'R';
constexpr char FailureTag = 'F';
constexpr std::size_t HeaderSize = 1 + sizeof(std::uint64_t);

bool WriteAll(int descriptor, const char* data, std::size_t size)
{
  while (size > 0)
  {
    const ssize_t written = ::write(descriptor, data, size);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return false;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

[[noreturn]] void RunChild(
  int descriptor, const std::function<std::string()>& work, double cpuSeconds)
{
  if (cpuSeconds > 0.0)
  {
    const rlim_t seconds = static_cast<rlim_t>(std::ceil(cpuSeconds));
    const rlimit limit = { seconds, seconds + 1 };
    ::setrlimit(RLIMIT_CPU, &limit);
  }
  // A crash must end the child plainly, not in handlers it inherited (a sanitizer's or a
  // fuzzer's, which would report the parent's input as their own finding).
  for (int fatal : { SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL })
  {
    std::signal(fatal, SIG_DFL);
  }
  char tag = ResultTag;
  std::string payload;
  try
  {
    payload = work();
  }
  catch (const std::exception& error)
  {
    tag = FailureTag;
    payload = error.what();
  }
  char header[HeaderSize];
  header[0] = tag;
  const std::uint64_t size = payload.size();
  std::memcpy(header + 1, &size, sizeof(size));
  const bool sent =
    WriteAll(descriptor, header, HeaderSize) && WriteAll(descriptor, payload.data(), size);
  // _exit: the parent's buffered output and atexit handlers are the parent's, not the child's.
  ::_exit(sent ? 0 : 1);
}

/// Everything the child sends, up to its end of the pipe closing.
std::string ReadAll(int descriptor)
{
  std::string received;
  char buffer[1 << 16];
  for (;;)
  {
    const ssize_t count = ::read(descriptor, buffer, sizeof(buffer));
    if (count < 0 && errno == EINTR)
    {
      continue;
    }
    if (count <= 0)
    {
      return received;
    }
    received.append(buffer, static_cast<std::size_t>(count));
  }
}

std::string DescribeEnd(int status)
{
  if (WIFSIGNALED(status))
  {
    const int signal = WTERMSIG(status);
    const char* name = ::strsignal(signal);
    return "killed by signal " + std::to_string(signal) +
      (name ? std::string(" (") + name + ")" : "");
  }
  if (WIFEXITED(status))
  {
    return "exited with status " + std::to_string(WEXITSTATUS(status)) + " before its result";
  }
  return "ended before its result";
}
} // namespace

std::string RunInChildProcess(const std::function<std::string()>& work, double cpuSeconds)
{
  int pipeEnds[2];
  if (::pipe(pipeEnds) != 0)
  {
    throw std::runtime_error(std::string("cannot open a pipe: ") + std::strerror(errno));
  }
  const pid_t child = ::fork();
  if (child < 0)
  {
    const int error = errno;
    ::close(pipeEnds[0]);
    ::close(pipeEnds[1]);
    throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(error));
  }
  if (child == 0)
  {
    ::close(pipeEnds[0]);
    RunChild(pipeEnds[1], work, cpuSeconds);
  }
  ::close(pipeEnds[1]);
  std::string received = ReadAll(pipeEnds[0]);
  ::close(pipeEnds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  std::uint64_t size = 0;
  if (received.size() >= HeaderSize)
  {
    std::memcpy(&size, received.data() + 1, sizeof(size));
  }
  const bool complete = received.size() >= HeaderSize && received.size() - HeaderSize == size &&
    WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!complete)
  {
    throw ChildProcessDied(DescribeEnd(status), WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  }
  const char tag = received[0];
  received.erase(0, HeaderSize);
  if (tag == FailureTag)
  {
    throw ChildProcessFailed(received);
  }
  return received;
}
#endif

} // namespace cli
} // namespace globalcube
