// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace globalcube
{
namespace cli
{
namespace
{
/// Throw UsageError for the first argument of @p command that none of its options took.
void RejectUnusedArguments(const CLI::App& command)
{
  const std::vector<std::string> unused = command.remaining();
  if (unused.empty())
  {
    return;
  }
  for (const std::string& argument : unused)
  {
    if (argument.size() > 1 && argument[0] == '-' && !IsNumber<double>(argument))
    {
      throw UsageError("unknown option '" + argument + "'");
    }
  }
  throw UsageError("unexpected argument '" + unused.front() + "'");
}
} // namespace

CLI::App* AddCommand(CLI::App& program, const std::string& name, const std::string& description,
  const std::function<void()>& run)
{
  CLI::App* command = program.add_subcommand(name, description);
  // The arguments nothing takes are kept, so that the error names the first of them.
  command->allow_extras();
  command->callback(
    [command, run]()
    {
      RejectUnusedArguments(*command->get_parent());
      RejectUnusedArguments(*command);
      run();
    });
  return command;
}

int RunCommandLine(CLI::App& program, int argc, char* argv[])
{
  program.allow_extras();
  try
  {
    program.parse(argc, argv);
    if (program.get_subcommands().empty())
    {
      const std::vector<std::string> unused = program.remaining();
      if (!unused.empty() && unused.front()[0] != '-')
      {
        throw UsageError(
          "unknown command '" + unused.front() + "' (see " + program.get_name() + " --help)");
      }
      RejectUnusedArguments(program);
      std::cout << program.help();
      return 1;
    }
    return 0;
  }
  catch (const CLI::ParseError& error)
  {
    if (error.get_exit_code() == 0)
    {
      return program.exit(error); // --help
    }
    std::cerr << program.get_name() << ": error: " << error.what() << "\n";
  }
  catch (const std::exception& error)
  {
    std::cerr << program.get_name() << ": error: " << error.what() << "\n";
  }
  return 1;
}

std::string FormatNumber(double value)
{
  char text[32];
  if (value == static_cast<double>(static_cast<long long>(value)) && std::abs(value) < 1e15)
  {
    std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(value));
  }
  else
  {
    std::snprintf(text, sizeof(text), "%g", value);
  }
  return text;
}

namespace
{
/// The check that a number satisfies @p test, described as "must be @p requirement".
CLI::Validator NumberThat(const std::function<bool(double)>& test, const std::string& requirement)
{
  return CLI::Validator(
    [test, requirement](std::string& text)
    {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      return end != text.c_str() && *end == '\0' && test(value)
        ? std::string()
        : "must be " + requirement + ", not '" + text + "'";
    },
    requirement);
}
} // namespace

CLI::Validator Between(double low, double high)
{
  return NumberThat([low, high](double value) { return value >= low && value <= high; },
    "between " + FormatNumber(low) + " and " + FormatNumber(high));
}

CLI::Validator AtLeast(double low)
{
  return NumberThat([low](double value) { return value >= low; }, ">= " + FormatNumber(low));
}

CLI::Validator Interval(char open, double low, double high, char close)
{
  return NumberThat(
    [=](double value)
    {
      return (open == '[' ? value >= low : value > low) &&
        (close == ']' ? value <= high : value < high);
    },
    "in " + std::string(1, open) + FormatNumber(low) + ", " + FormatNumber(high) +
      std::string(1, close));
}

} // namespace cli
} // namespace globalcube
