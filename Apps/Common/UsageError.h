// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file UsageError.h
 * The error of a command-line run that the user can fix (a bad option, a missing or malformed
 * file, bad data): printed as one line, exit status 1.
 */
#ifndef globalcube_UsageError_h
#define globalcube_UsageError_h

#include <stdexcept>

namespace globalcube
{
namespace cli
{

struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

} // namespace cli
} // namespace globalcube

#endif
