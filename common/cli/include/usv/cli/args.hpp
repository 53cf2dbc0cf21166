#pragma once
// A small declarative argument parser: declare options, parse, read typed values.
//   ArgParser p("usv eval", "Runs a planner over episodes in process.");
//   p.option("--episodes", "N", "how many episodes", "5");
//   p.flag("--verbose", "print every step");
//   p.parse(argc, argv);            // throws UsageError; handles --help
//   int n = p.get_int_at_least("--episodes", 1);  // an error below 1, not a default
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by parse() after printing help, so the caller can exit 0.
struct HelpRequested {};

class ArgParser {
 public:
  ArgParser(std::string program, std::string summary);

  // An option with a value. `fallback` empty and required true: must be given.
  void option(const std::string& name, const std::string& metavar, const std::string& help,
              std::optional<std::string> fallback = std::nullopt, bool required = false);
  // An option that may repeat (e.g. --topic a --topic b).
  void multi_option(const std::string& name, const std::string& metavar, const std::string& help);
  void flag(const std::string& name, const std::string& help);
  void positional(const std::string& name, const std::string& help, bool required = true);
  // Remaining positionals after the declared ones (e.g. topic names).
  void rest(const std::string& name, const std::string& help);

  void parse(int argc, const char* const* argv);  // argv[0] is not a program name here
  void parse(const std::vector<std::string>& args);

  bool has(const std::string& name) const;
  bool flag_set(const std::string& name) const;
  std::string get(const std::string& name) const;
  std::optional<std::string> get_optional(const std::string& name) const;
  // An option naming a file to write, checked before any work: not a folder, and no file
  // where its folders go (`usv eval --json /tmp` ran every episode, then lost them at the end).
  std::optional<std::string> get_output_file(const std::string& name) const;
  std::vector<std::string> get_all(const std::string& name) const;
  long long get_int_at_least(const std::string& name, long long min_value) const;
  // An integer in min_value..max_value, an error beyond either.
  long long get_int_between(const std::string& name, long long min_value,
                            long long max_value) const;
  // The same for an int option (a count past INT_MAX used to wrap round when cast to int:
  // --episodes 10000000000 became 1,410,065,408).
  int get_int_in(const std::string& name, int min_value,
                 int max_value = std::numeric_limits<int>::max()) const;
  double get_double(const std::string& name) const;
  // A number in [min_value, max_value], an error beyond either (seconds past ~292 years
  // overflow the clocks' nanoseconds: bag play --delay 1e300 did not wait at all).
  double get_double_in(const std::string& name, double min_value, double max_value) const;
  // "true" or "false" (as a launch argument passes it); anything else is an error.
  bool get_bool(const std::string& name) const;
  const std::vector<std::string>& rest_values() const { return rest_; }

  std::string help() const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  struct Spec {
    std::string name, metavar, help;
    std::optional<std::string> fallback;
    bool required = false, is_flag = false, multi = false;
  };
  struct Positional {
    std::string name, help;
    bool required;
  };
  const Spec* find(const std::string& name) const;

  std::string program_, summary_;
  std::vector<Spec> specs_;
  std::vector<Positional> positionals_;
  std::optional<Positional> rest_spec_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> rest_;
};

}  // namespace usv::cli
