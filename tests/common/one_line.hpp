// "One clear line" checks: bad input reaches the user as a single line that names the input
// and says what is wrong, whether it comes as an exception's message or as a failed
// command's stderr. Each returns a gtest AssertionResult, so a failure is reported at the
// caller's line with the text that was wrong: EXPECT_TRUE(fails_with_one_clear_line(r, path)).
#pragma once

#include "common/command.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace dancenet::test {

// `message` is one line (no line break) containing `input` and, when given, `problem`.
inline ::testing::AssertionResult is_one_clear_line(const std::string& message, const std::string& input,
                                                    const std::string& problem = "") {
  if (message.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "more than one line:\n" << message;
  if (message.find(input) == std::string::npos)
    return ::testing::AssertionFailure() << "does not name '" << input << "': " << message;
  if (message.find(problem) == std::string::npos)
    return ::testing::AssertionFailure() << "does not say '" << problem << "': " << message;
  return ::testing::AssertionSuccess();
}

// The message of the std::runtime_error that `f()` throws; empty when it throws none.
template <class F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// `f()` throws std::runtime_error whose message is one clear line naming `input` and `problem`.
template <class F>
::testing::AssertionResult throws_one_clear_line(F&& f, const std::string& input, const std::string& problem = "") {
  const std::string message = error_message(f);
  if (message.empty()) return ::testing::AssertionFailure() << "no error (or an empty message) for '" << input << "'";
  return is_one_clear_line(message, input, problem);
}

// The command failed with exit status 1, wrote nothing to stdout and wrote exactly one line
// to stderr, "dancenet: ..." ending in a line break, naming `input` and `problem`.
inline ::testing::AssertionResult fails_with_one_clear_line(const CommandResult& r, const std::string& input,
                                                            const std::string& problem = "") {
  if (r.status != 1) return ::testing::AssertionFailure() << "expected exit status 1; " << r;
  if (!r.out.empty()) return ::testing::AssertionFailure() << "wrote to stdout; " << r;
  if (r.err.rfind("dancenet: ", 0) != 0 || r.err.back() != '\n')
    return ::testing::AssertionFailure() << "stderr is not a \"dancenet: ...\" line; " << r;
  return is_one_clear_line(r.err.substr(0, r.err.size() - 1), input, problem);
}

}  // namespace dancenet::test
