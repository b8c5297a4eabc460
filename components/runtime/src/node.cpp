// The component runtime's front: Node's API over NodeImpl (node_impl.hpp), and run_component.
#include "conbe/runtime/node.hpp"

#include "node_command_line.hpp"
#include "node_impl.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace conbe::rt {

Node::Node(std::string name, Parameters params, int argc, char** argv, NodeOptions options)
    : impl_(std::make_unique<detail::NodeImpl>(std::move(name), std::move(params), argc, argv, options)) {}

Node::~Node() = default;

const std::string& Node::name() const { return impl_->name_; }
const Parameters& Node::params() const { return impl_->params_; }
const Logger& Node::log() const { return impl_->log_; }

std::string Node::dds_topic_name(const std::string& topic) { return rt::dds_topic_name(topic); }

std::shared_ptr<detail::WriterImpl> Node::make_writer(const std::string& topic, Qos qos, const TypeInfo& type) {
  impl_->check_publisher_declared(dds_topic_name(topic), qos, type);
  return impl_->make_writer(topic, qos, type);
}

Subscription Node::make_reader(const std::string& topic, Qos qos, const TypeInfo& type, std::function<void(const void*)> cb) {
  return Subscription(impl_->make_reader(dds_topic_name(topic), qos, type, std::move(cb)) + 1);
}

Subscription Node::make_reader_with_origin(const std::string& topic, Qos qos, const TypeInfo& type,
                                           std::function<void(const void*, const SampleOrigin&)> cb) {
  return Subscription(impl_->make_reader(dds_topic_name(topic), qos, type, std::move(cb), true) + 1);
}

Subscription Node::subscribe_json(const std::string& dds_topic, const std::string& type_name, Qos qos,
                                  std::function<void(const std::string&)> callback) {
  const TypeInfo* type = find_type(type_name);
  if (!type) throw std::runtime_error("unknown type '" + type_name + "' on topic " + dds_topic);
  return Subscription(impl_->make_reader(dds_topic, qos, *type,
                                         [type, cb = std::move(callback)](const void* sample) { cb(type->to_json(sample)); }) +
                      1);
}

RawPublisher Node::raw_publisher(const std::string& dds_topic, const std::string& type_name, Qos qos) {
  // make_writer takes the ROS form: "rt/x" is the absolute "/x".
  const std::string ros_topic = dds_topic.rfind("rt/", 0) == 0 ? dds_topic.substr(2) : "/" + dds_topic;
  return RawPublisher(make_writer(ros_topic, qos, raw_type_info(type_name)));
}

Subscription Node::subscribe_raw(const std::string& dds_topic, const std::string& type_name, Qos qos,
                                 std::function<void(const RawMessage&)> callback) {
  return Subscription(impl_->make_reader(dds_topic, qos, raw_type_info(type_name),
                                         [cb = std::move(callback)](const void* sample) {
                                           cb(*static_cast<const RawMessage*>(sample));
                                         }) +
                      1);
}

bool Node::unsubscribe(Subscription& subscription) {
  if (!subscription.valid()) return false;
  const bool removed = impl_->unsubscribe(static_cast<size_t>(subscription.id_ - 1));
  subscription = Subscription();
  return removed;
}

bool RawPublisher::publish(const RawMessage& msg) const { return detail::writer_write(*writer_, &msg); }
int RawPublisher::matched_subscribers() const { return detail::writer_matched(*writer_); }
const std::string& RawPublisher::topic() const { return detail::writer_topic(*writer_); }

void Node::every(std::chrono::nanoseconds period, std::function<void()> callback) {
  impl_->executor_.add_timer(period, std::move(callback));
}

void Node::at(std::chrono::steady_clock::time_point when, std::function<void()> callback) {
  impl_->executor_.add_timer_at(when, std::move(callback));
}

void Node::on_graph_change(std::function<void()> callback) { impl_->on_graph_change(std::move(callback)); }

void Node::set_status(Health level, const std::string& message) { impl_->set_status(level, message); }
void Node::set_value(const std::string& key, const std::string& value) { impl_->set_value(key, value); }

void Node::set_value(const std::string& key, double value) {
  std::ostringstream out;
  out << value;
  set_value(key, out.str());
}

int Node::spin() { return impl_->spin(); }
void Node::on_stop(std::function<void()> hook) { impl_->add_stop_hook(std::move(hook)); }
void Node::shutdown(int exit_code) { impl_->executor_.stop(exit_code); }
bool Node::ok() const { return !impl_->executor_.stopped(); }

bool Node::wait_for_topics(const std::vector<std::string>& topics, std::chrono::milliseconds timeout) {
  std::vector<std::string> dds_names;
  for (const auto& t : topics) dds_names.push_back(dds_topic_name(t));
  return impl_->graph_.wait_for(dds_names, timeout, [this] { return impl_->executor_.stopped(); });
}

bool Node::wait_until_paired(std::chrono::milliseconds timeout) { return impl_->wait_until_paired(timeout); }
bool Node::gates_every_pair() const { return impl_->gates_every_pair(); }
std::optional<std::string> Node::unpaired_pair() { return impl_->unpaired_pair(); }

std::vector<EndpointInfo> Node::endpoints() const { return impl_->graph_.endpoints(); }

std::vector<ParticipantInfo> Node::participants() const { return impl_->participants(); }

int run_component(const std::string& name, Parameters params, int argc, char** argv,
                  const std::function<void(Node&)>& setup, NodeOptions options) {
  try {
    Node node(name, std::move(params), argc, argv, options);
    setup(node);
    // Tell conbe-launch that this component is set up (its ordered start waits for it).
    if (const char* ready = std::getenv("CONBE_READY_FILE"); ready && *ready) std::ofstream(ready) << getpid() << "\n";
    const int code = node.spin();
    node.log().info("stopped");
    return code;
  } catch (const detail::ExitRequested& exit) {
    return exit.code;
  } catch (const ConfigError& e) {
    Logger(name).error("configuration error: ", e.what());
    return 2;
  } catch (const std::exception& e) {
    Logger(name).error(e.what());
    return 1;
  }
}

}  // namespace conbe::rt
