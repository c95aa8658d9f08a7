// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChildProcess.h
 * Work that may crash the process, run in a forked child. VTK 9.2's XML readers crash (SIGSEGV,
 * heap corruption) on malformed files in more ways than can be recognised beforehand
 * (ReaderHazards.h lists the ones Fuzz.ImageInput found first, and each long fuzz run finds
 * another; some make it loop), so the command line reads its input in a child: a
 * reader that dies there, or runs past its CPU time, becomes a clear error here, and the parent
 * only ever parses what the child wrote itself.
 */
#ifndef globalcube_ChildProcess_h
#define globalcube_ChildProcess_h

#include <functional>
#include <stdexcept>
#include <string>

namespace globalcube
{
namespace cli
{

/// The child died before it sent its result back (a signal, or an exit without a result).
struct ChildProcessDied : std::runtime_error
{
  ChildProcessDied(const std::string& what, int signal)
    : std::runtime_error(what)
    , Signal(signal)
  {
  }
  int Signal; ///< the signal that ended the child, 0 for an exit
};

/// An exception the child's work threw, with its message.
struct ChildProcessFailed : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/**
 * Run @p work in a forked child process and return the string it returned. Throws
 * ChildProcessFailed with the message of an exception @p work throws, and ChildProcessDied,
 * saying how it ended, when the child ends without sending its result. With @p cpuSeconds > 0
 * the child is stopped (SIGXCPU) after that much CPU time: a reader that loops forever ends too.
 * Call it before starting threads: the child holds only the calling one. (Where there is no
 * fork, @p work runs here, without a time limit.)
 */
std::string RunInChildProcess(const std::function<std::string()>& work, double cpuSeconds = 0.0);

} // namespace cli
} // namespace globalcube

#endif
