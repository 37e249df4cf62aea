#pragma once
// The message of the error a call throws, for tests that check what a rejection says.
#include <exception>
#include <string>

namespace heli::test {

/// The what() of the `Error` that `f()` throws, "" if it throws nothing. An exception of
/// another type escapes (and fails the test that expected `Error`).
template <typename Error = std::exception, typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace heli::test
