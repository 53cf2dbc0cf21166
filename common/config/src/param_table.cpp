#include "usv/config/param_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace usv::config {

Range Range::positive() {
  Range r;
  r.lo_ = 0.0;
  r.lo_open_ = true;
  return r;
}

Range Range::non_negative() {
  Range r;
  r.lo_ = 0.0;
  return r;
}

Range Range::between(double lo, double hi) {
  Range r;
  r.lo_ = lo;
  r.hi_ = hi;
  return r;
}

Range Range::above_up_to(double lo, double hi) {
  Range r = between(lo, hi);
  r.lo_open_ = true;
  return r;
}

Range Range::or_off(double off) const {
  Range r = *this;
  r.off_ = off;
  return r;
}

bool Range::contains(double v) const {
  if (is_any()) return true;
  if (std::isnan(v)) return false;
  if (off_ && v == *off_) return true;
  if (lo_ && (lo_open_ ? !(v > *lo_) : !(v >= *lo_))) return false;
  if (hi_ && !(v <= *hi_)) return false;
  return true;
}

std::string Range::text(bool integer) const {
  std::string body;
  if (lo_ && !hi_) {
    if (*lo_ == 0.0)
      body = lo_open_ ? "positive" : "non-negative";
    else
      body = (lo_open_ ? "> " : ">= ") + format_number(*lo_);
  } else if (hi_ && !lo_) {
    body = "<= " + format_number(*hi_);
  } else if (lo_ && hi_) {
    if (lo_open_)
      body = "in (" + format_number(*lo_) + ", " + format_number(*hi_) + "]";
    else if (integer && *hi_ == *lo_ + 1)
      body = format_number(*lo_) + " or " + format_number(*hi_);
    else
      body = format_number(*lo_) + ".." + format_number(*hi_);
  } else {
    body = "any value";
  }
  return off_ ? format_number(*off_) + " (off) or " + body : body;
}

std::string format_number(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

std::string format_params(const std::vector<ParamInfo>& params, const std::string& indent) {
  std::size_t key_w = 0, type_w = 0, def_w = 0, range_w = 0;
  for (const auto& p : params) {
    key_w = std::max(key_w, p.key.size());
    type_w = std::max(type_w, p.type.size());
    def_w = std::max(def_w, p.default_value.size());
    range_w = std::max(range_w, p.range.size());
  }
  auto pad = [](const std::string& s, std::size_t w) {
    return s + std::string(w - s.size() + 2, ' ');
  };
  std::string out;
  for (const auto& p : params) {
    std::string line = indent + pad(p.key, key_w) + pad(p.type, type_w) +
                       pad(p.default_value, def_w) + pad(p.range, range_w) + p.doc;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace usv::config
