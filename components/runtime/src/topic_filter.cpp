#include "conbe/runtime/topic_filter.hpp"

#include <fnmatch.h>

#include <sstream>

namespace conbe::rt {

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

std::string TopicFilter::joined(const std::string& separator) const {
  if (patterns_.empty()) return "*";
  std::string out;
  for (const auto& p : patterns_) out += (out.empty() ? "" : separator) + p;
  return out;
}

TopicFilter TopicFilter::from_announced(const std::string& text) {
  std::vector<std::string> patterns;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) patterns.push_back(line);
  return TopicFilter(std::move(patterns));
}

std::string ros_topic_of(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/", 0) != 0) return "";
  return dds_topic.substr(2);
}

}  // namespace conbe::rt
