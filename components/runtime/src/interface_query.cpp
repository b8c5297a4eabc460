#include "conbe/runtime/interface_query.hpp"

#include "conbe/process/child.hpp"

#include <poll.h>

#include <optional>
#include <stdexcept>

namespace conbe::rt {

namespace {

// Exit code 2 is a conbe component refusing its parameters: its own message says why. Any other
// failure, no answer, or output that is no interface may well be a program that is no conbe
// component (kNotAConbeComponentHint).

std::string last_line(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const auto nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

/// The interface's JSON in what the child printed: from the last line that opens an object at its
/// first column (to_json's top level) to the end. A line a component logged before (its stdout and
/// stderr share one pipe) is not part of it.
std::string json_part(const std::string& output) {
  const auto start = output.rfind("\n{");
  return start == std::string::npos ? output : output.substr(start + 1);
}

/// One `EXE --interface ...` being asked.
struct Query {
  std::string exe;
  std::optional<process::Child> child;
  std::string output;
  bool reading = false;  // its output is still open
  InterfaceAnswer answer;
};

std::string seconds(std::chrono::milliseconds d) { return std::to_string(static_cast<double>(d.count()) / 1000.0) + " s"; }

/// How `q` ended, once its output closed (or the deadline passed: `timed_out`).
void conclude(Query& q, bool timed_out, std::chrono::milliseconds timeout) {
  if (timed_out) {
    q.child->stop(std::chrono::milliseconds(0));
    q.answer.error = q.exe + " --interface did not answer within " + seconds(timeout) + kNotAConbeComponentHint;
    return;
  }
  const auto status = q.child->wait(timeout);
  if (!status) {
    q.child->stop(std::chrono::milliseconds(0));
    q.answer.error = q.exe + " --interface closed its output but did not end within " + seconds(timeout);
    return;
  }
  if (status->code() != 0) {
    q.answer.error = q.exe + " --interface failed (" + status->describe() + ")" +
                     (q.output.empty() ? std::string("") : ": " + last_line(q.output)) + (status->code() == 2 ? "" : kNotAConbeComponentHint);
    return;
  }
  try {
    auto interfaces = interfaces_from_json(json_part(q.output), q.exe + " --interface");
    if (interfaces.size() == 1) {
      q.answer.interface = std::move(interfaces.front());
    } else {
      q.answer.error = q.exe + " --interface printed " + std::to_string(interfaces.size()) + " interfaces, not one";
    }
  } catch (const ConfigError& e) {  // InterfaceError, or the reader's own (no JSON object at all)
    q.answer.error = e.what() + std::string(kNotAConbeComponentHint);
  }
}

}  // namespace

std::vector<InterfaceAnswer> query_interfaces(const std::vector<std::vector<std::string>>& commands,
                                              std::chrono::milliseconds timeout) {
  std::vector<Query> queries(commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    Query& q = queries[i];
    if (commands[i].empty()) {
      q.answer.error = "query_interface: no executable";
      continue;
    }
    q.exe = commands[i].front();
    process::SpawnOptions options;
    options.argv = {q.exe, "--interface"};
    options.argv.insert(options.argv.end(), commands[i].begin() + 1, commands[i].end());
    options.null_stdin = true;
    options.output = process::Output::Pipe;
    options.stop_grace = std::chrono::milliseconds(0);  // a child that did not answer is killed at once
    try {
      q.child.emplace(std::move(options));
      q.reading = true;
    } catch (const std::runtime_error& e) {
      q.answer.error = q.exe + ": cannot start it: " + e.what();
    }
  }

  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    std::vector<pollfd> fds;
    for (auto& q : queries)
      if (q.reading && !(q.reading = q.child->read_output(q.output))) conclude(q, false, timeout);
    for (const auto& q : queries)
      if (q.reading) fds.push_back({q.child->output_fd(), POLLIN, 0});
    if (fds.empty()) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      for (auto& q : queries)
        if (q.reading) conclude(q, true, timeout);
      break;
    }
    ::poll(fds.data(), fds.size(), static_cast<int>(left.count()));
  }

  std::vector<InterfaceAnswer> answers;
  answers.reserve(queries.size());
  for (auto& q : queries) answers.push_back(std::move(q.answer));
  return answers;
}

ComponentInterface query_interface(const std::vector<std::string>& command, std::chrono::milliseconds timeout) {
  auto answer = std::move(query_interfaces({command}, timeout).front());
  if (!answer.interface) throw InterfaceError(answer.error);
  return std::move(*answer.interface);
}

}  // namespace conbe::rt
