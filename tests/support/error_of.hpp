#pragma once
// The message a bad-input test checks: what() of the exception of type E that `f`
// throws, or "" when it throws none (so EXPECT_EQ(error_of(...), "...") fails readably).
#include <exception>
#include <string>
#include <utility>

namespace usv::testing {

template <class E = std::exception, class F>
std::string error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace usv::testing
