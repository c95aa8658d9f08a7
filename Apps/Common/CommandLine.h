// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CommandLine.h
 * The arguments of the command-line programs, parsed by CLI11 (the copy ParaView's VTK ships,
 * VTK::cli11): a subcommand per task, typed options with their help text and the checks of their
 * values, and every error as one line on stderr with exit status 1.
 */
#ifndef globalcube_CommandLine_h
#define globalcube_CommandLine_h

#include "Settings.h"
#include "UsageError.h"

#include <vtk_cli11.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace globalcube
{
namespace cli
{

/// Threads a run may ask for on the command line (the filters take any number).
constexpr int MaximumThreads = 4096;

/**
 * Add the subcommand @p name to @p program; @p run is called once its arguments are parsed and
 * checked. An argument that none of its options or positionals takes is an error ("unknown option
 * '--frame'").
 */
CLI::App* AddCommand(CLI::App& program, const std::string& name, const std::string& description,
  const std::function<void()>& run);

/**
 * Parse @p argv and run the subcommand it names. --help prints the help (status 0); no
 * arguments print it too (status 1); an error prints "PROGRAM: error: MESSAGE" on stderr and
 * returns 1.
 */
int RunCommandLine(CLI::App& program, int argc, char* argv[]);

/// @p value as the help and the messages print it (integers without a fraction or exponent).
std::string FormatNumber(double value);

/// Whether @p text is a number of type @p Number: a whole number in its range, or a finite one.
template <typename Number>
bool IsNumber(const std::string& text)
{
  std::istringstream stream(text);
  Number value{};
  stream >> value;
  const bool whole = stream && stream.peek() == std::char_traits<char>::eof();
  if constexpr (std::is_integral<Number>::value)
  {
    // istream reads "-1" into an unsigned integer as its complement.
    return whole && (std::is_signed<Number>::value || text.find('-') == std::string::npos);
  }
  else
  {
    return whole && std::abs(static_cast<double>(value)) <= std::numeric_limits<double>::max();
  }
}

/// The check that a value is a @p Number ("needs a whole number, not '1.5'").
template <typename Number>
CLI::Validator NumberOf()
{
  const std::string kind = std::is_integral<Number>::value ? "a whole number" : "a number";
  return CLI::Validator([kind](std::string& text)
    { return IsNumber<Number>(text) ? std::string() : "needs " + kind + ", not '" + text + "'"; },
    "");
}

///@{
/**
 * Checks of an option's value, each failing with "must be ..., not 'VALUE'" (CLI11 puts the
 * option's name in front, "--framebuffer: must be between 1 and 1024, not '0'"): numbers from
 * @p low to @p high; numbers >= @p low; numbers in an interval whose ends are closed ('[', ']') or
 * open ('(', ')'); the choices of a vocabulary of Settings.h (ChoiceNames).
 */
CLI::Validator Between(double low, double high);
CLI::Validator AtLeast(double low);
CLI::Validator Interval(char open, double low, double high, char close);
template <typename Choice>
CLI::Validator ChoiceOf()
{
  return CLI::Validator(
    [](std::string& text)
    {
      Choice choice{};
      return ParseChoice(text, choice)
        ? std::string()
        : "must be " + ListChoiceTokens<Choice>() + ", not '" + text + "'";
    },
    ListChoiceTokens<Choice>());
}
///@}

namespace detail
{
template <typename T>
struct ListOf
{
  using Element = T;
  static constexpr bool IsList = false;
};
template <typename T>
struct ListOf<std::vector<T>>
{
  using Element = T;
  static constexpr bool IsList = true;
};

template <typename T>
std::string DefaultText(const T& value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}
inline std::string DefaultText(const std::string& value)
{
  return value;
}
template <typename T>
std::string DefaultText(const std::vector<T>& values)
{
  std::string text;
  for (const T& value : values)
  {
    text += (text.empty() ? "" : ",") + DefaultText(value);
  }
  return text;
}

/// A list option takes its values comma-separated; a number must be one (NumberOf).
template <typename T>
CLI::Option* Typed(CLI::Option* option)
{
  using Element = typename ListOf<T>::Element;
  if constexpr (ListOf<T>::IsList)
  {
    option->delimiter(',');
  }
  if constexpr (std::is_arithmetic<Element>::value)
  {
    option->check(NumberOf<Element>());
  }
  return option;
}
} // namespace detail

/**
 * Option @p name into @p value, whose value now is shown as the default. A list (std::vector) is
 * comma-separated; a number must be well-formed for its type.
 */
template <typename T>
CLI::Option* AddOption(
  CLI::App& command, const std::string& name, T& value, const std::string& help)
{
  return detail::Typed<T>(command.add_option(name, value, help))
    ->default_str(detail::DefaultText(value));
}

/**
 * Option @p name that calls @p set on @p object with its value, only when it is given: the
 * object's own default (@p current, shown in the help) stays otherwise.
 */
template <typename Object, typename Base, typename Value>
CLI::Option* AddSetting(CLI::App& command, const std::string& name, Object* object,
  void (Base::*set)(Value), Value current, const std::string& help)
{
  return detail::Typed<Value>(
    command.add_option_function<Value>(
      name, [object, set](const Value& value) { (object->*set)(value); }, help))
    ->default_str(detail::DefaultText(current));
}

/// Option @p name into @p choice, a choice of a vocabulary of Settings.h, by its name or token.
template <typename Choice>
CLI::Option* AddChoiceOption(
  CLI::App& command, const std::string& name, Choice& choice, const std::string& help)
{
  return command
    .add_option_function<std::string>(
      name, [&choice](const std::string& text) { ParseChoice(text, choice); }, help)
    ->check(ChoiceOf<Choice>())
    ->default_str(GetChoiceToken(choice));
}

/// Option @p name into @p choices, a comma-separated list of choices (its default as it is now).
template <typename Choice>
CLI::Option* AddChoiceListOption(
  CLI::App& command, const std::string& name, std::vector<Choice>& choices, const std::string& help)
{
  std::string tokens;
  for (Choice choice : choices)
  {
    tokens += (tokens.empty() ? "" : ",") + GetChoiceToken(choice);
  }
  return command
    .add_option_function<std::vector<std::string>>(
      name,
      [&choices](const std::vector<std::string>& texts)
      {
        choices.assign(texts.size(), Choice{});
        for (std::size_t n = 0; n < texts.size(); ++n)
        {
          ParseChoice(texts[n], choices[n]);
        }
      },
      help)
    ->delimiter(',')
    ->check(ChoiceOf<Choice>())
    ->default_str(tokens);
}

} // namespace cli
} // namespace globalcube

#endif
