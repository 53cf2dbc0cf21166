#pragma once
// Every main's outer shell: turns --help into exit 0, a usage error into exit 2, and
// any other error into a one-line message on stderr and exit 1. No exception ever
// escapes to std::terminate.
#include <exception>
#include <functional>
#include <iostream>

#include "usv/cli/args.hpp"

namespace usv::cli {

inline int guarded_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const HelpRequested&) {
    return 0;
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace usv::cli
