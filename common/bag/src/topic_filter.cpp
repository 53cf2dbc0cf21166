#include "topic_filter.hpp"

#include <stdexcept>

#include "usv/dds/topic_names.hpp"

namespace usv::bag {

using usv::dds::dds_topic_name;
using usv::dds::ros_topic_name;

TopicFilter::TopicFilter(bool all_topics, const std::vector<std::string>& topics,
                         const std::string& include_regex, const std::string& exclude_regex)
    : all_topics_(all_topics) {
  if (!include_regex.empty()) include_.emplace(include_regex, std::regex::ECMAScript);
  if (!exclude_regex.empty()) exclude_.emplace(exclude_regex, std::regex::ECMAScript);
  for (const auto& t : topics) topics_.insert(dds_topic_name(t));
  if (!all_topics_ && topics_.empty() && !include_) {
    throw std::runtime_error("nothing to record: give -a, topics or -e REGEX");
  }
}

bool TopicFilter::wanted(const std::string& topic) const {
  const std::string ros = ros_topic_name(topic);
  bool ok =
      all_topics_ || topics_.count(topic) ||
      (include_ && (std::regex_search(topic, *include_) || std::regex_search(ros, *include_)));
  if (ok && exclude_ &&
      (std::regex_search(topic, *exclude_) || std::regex_search(ros, *exclude_))) {
    ok = false;
  }
  return ok;
}

}  // namespace usv::bag
