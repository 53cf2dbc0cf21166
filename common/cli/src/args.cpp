#include "usv/cli/args.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace usv::cli {

ArgParser::ArgParser(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {
  flag("--help", "show this help and exit");
}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help,
                       std::optional<std::string> fallback, bool required) {
  specs_.push_back({name, metavar, help, std::move(fallback), required, false, false});
}

void ArgParser::multi_option(const std::string& name, const std::string& metavar,
                             const std::string& help) {
  specs_.push_back({name, metavar, help, std::nullopt, false, false, true});
}

void ArgParser::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, "", help, std::nullopt, false, true, false});
}

void ArgParser::positional(const std::string& name, const std::string& help, bool required) {
  positionals_.push_back({name, help, required});
}

void ArgParser::rest(const std::string& name, const std::string& help) {
  rest_spec_ = Positional{name, help, false};
}

const ArgParser::Spec* ArgParser::find(const std::string& name) const {
  for (const auto& s : specs_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

void ArgParser::fail(const std::string& message) const {
  throw UsageError(program_ + ": " + message + " (see " + program_ + " --help)");
}

void ArgParser::parse(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 0; i < argc; ++i) args.emplace_back(argv[i]);
  parse(args);
}

void ArgParser::parse(const std::vector<std::string>& args) {
  std::size_t next_positional = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg.size() > 1 && arg[0] == '-' &&
        !(arg.size() > 1 && std::isdigit(static_cast<unsigned char>(arg[1])))) {
      std::optional<std::string> inline_value;
      if (const auto eq = arg.find('='); eq != std::string::npos) {
        inline_value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
      }
      const Spec* spec = find(arg);
      if (!spec) fail("unknown option " + arg);
      if (spec->is_flag) {
        if (inline_value) fail(arg + " takes no value");
        if (arg == "--help") {
          std::cout << help();
          throw HelpRequested{};
        }
        values_[arg].push_back("1");
        continue;
      }
      std::string value;
      if (inline_value)
        value = *inline_value;
      else if (i + 1 < args.size())
        value = args[++i];
      else
        fail(arg + " needs a value (" + spec->metavar + ")");
      if (!spec->multi && values_.count(arg)) fail(arg + " given twice");
      values_[arg].push_back(value);
      continue;
    }
    if (next_positional < positionals_.size()) {
      values_[positionals_[next_positional++].name].push_back(arg);
    } else if (rest_spec_) {
      rest_.push_back(arg);
    } else {
      fail("unexpected argument \"" + arg + "\"");
    }
  }
  for (std::size_t k = next_positional; k < positionals_.size(); ++k) {
    if (positionals_[k].required) fail("missing " + positionals_[k].name);
  }
  for (const auto& s : specs_) {
    if (s.required && !values_.count(s.name))
      fail("missing required option " + s.name + " " + s.metavar);
  }
}

bool ArgParser::has(const std::string& name) const {
  if (values_.count(name)) return true;
  const Spec* s = find(name);
  return s && s->fallback.has_value();
}

bool ArgParser::flag_set(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> ArgParser::get_optional(const std::string& name) const {
  const auto it = values_.find(name);
  if (it != values_.end()) return it->second.back();
  const Spec* s = find(name);
  if (s && s->fallback) return s->fallback;
  return std::nullopt;
}

std::optional<std::string> ArgParser::get_output_file(const std::string& name) const {
  const auto value = get_optional(name);
  if (!value) return std::nullopt;
  namespace fs = std::filesystem;
  const fs::path path(*value);
  std::error_code ec;
  if (value->empty()) fail(name + ": expected a file to write, got an empty name");
  if (value->back() == '/' || fs::is_directory(path, ec))
    fail(name + ": " + *value + " is a folder; expected a file to write");
  // The nearest folder of the path that exists must be one (the rest is created).
  for (fs::path up = path.parent_path(); !up.empty(); up = up.parent_path()) {
    if (fs::exists(up, ec)) {
      if (!fs::is_directory(up, ec)) fail(name + ": " + up.string() + " is a file, not a folder");
      break;
    }
    if (up == up.parent_path()) break;
  }
  return value;
}

std::string ArgParser::get(const std::string& name) const {
  auto v = get_optional(name);
  if (!v) fail("missing " + name);
  return *v;
}

std::vector<std::string> ArgParser::get_all(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

long long ArgParser::get_int_at_least(const std::string& name, long long min_value) const {
  const std::string v = get(name);
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE)
    fail(name + ": expected an integer, got \"" + v + "\"");
  if (x < min_value) fail(name + ": must be at least " + std::to_string(min_value) + ", got " + v);
  return x;
}

long long ArgParser::get_int_between(const std::string& name, long long min_value,
                                     long long max_value) const {
  const long long x = get_int_at_least(name, min_value);
  if (x > max_value)
    fail(name + ": must be at most " + std::to_string(max_value) + ", got " + get(name));
  return x;
}

int ArgParser::get_int_in(const std::string& name, int min_value, int max_value) const {
  return static_cast<int>(get_int_between(name, min_value, max_value));
}

double ArgParser::get_double(const std::string& name) const {
  const std::string v = get(name);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x))
    fail(name + ": expected a number, got \"" + v + "\"");
  return x;
}

double ArgParser::get_double_in(const std::string& name, double min_value, double max_value) const {
  const double x = get_double(name);
  if (x < min_value || x > max_value) {
    std::ostringstream range;
    range << min_value << " to " << max_value;
    fail(name + ": expected a number from " + range.str() + ", got " + get(name));
  }
  return x;
}

bool ArgParser::get_bool(const std::string& name) const {
  const std::string v = get(name);
  if (v == "true") return true;
  if (v == "false") return false;
  fail(name + ": expected true or false, got \"" + v + "\"");
}

std::string ArgParser::help() const {
  std::ostringstream out;
  out << "usage: " << program_;
  for (const auto& p : positionals_)
    out << (p.required ? " " : " [") << p.name << (p.required ? "" : "]");
  if (rest_spec_) out << " [" << rest_spec_->name << "...]";
  out << " [options]\n\n" << summary_ << "\n\n";
  for (const auto& p : positionals_) out << "  " << p.name << "\n      " << p.help << "\n";
  if (rest_spec_) out << "  " << rest_spec_->name << "...\n      " << rest_spec_->help << "\n";
  out << "options:\n";
  for (const auto& s : specs_) {
    out << "  " << s.name << (s.metavar.empty() ? "" : " " + s.metavar) << "\n      " << s.help;
    if (s.fallback) out << " (default: " << *s.fallback << ")";
    if (s.required) out << " (required)";
    if (s.multi) out << " (may repeat)";
    out << "\n";
  }
  return out.str();
}

}  // namespace usv::cli
