#include "conbe/record/topic_filter.hpp"

#include <fnmatch.h>

namespace conbe::record {

TopicFilter::TopicFilter(std::vector<std::string> patterns) : patterns_(std::move(patterns)) {
  // A pattern without a leading '/' is relative to conbe's namespace, as topics are in the components.
  for (auto& p : patterns_)
    if (!p.empty() && p[0] != '/' && p[0] != '*') p = "/conbe/" + p;
}

bool TopicFilter::matches(const std::string& ros_topic) const {
  if (patterns_.empty()) return true;
  for (const auto& p : patterns_)
    if (::fnmatch(p.c_str(), ros_topic.c_str(), 0) == 0) return true;
  return false;
}

std::string ros_topic_of(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/", 0) != 0) return "";
  return dds_topic.substr(2);
}

}  // namespace conbe::record
