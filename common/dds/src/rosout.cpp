#include "usv/dds/rosout.hpp"

#include <cstdio>
#include <exception>

#include "usv/dds/qos.hpp"
#include "usv/dds/ros_time.hpp"
#include "usv/dds/security.hpp"

namespace usv::dds {

const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "DEBUG";
    case LogLevel::kInfo: return "INFO";
    case LogLevel::kWarn: return "WARN";
    case LogLevel::kError: return "ERROR";
    case LogLevel::kFatal: return "FATAL";
  }
  return "?";
}

RosoutLogger::RosoutLogger(DdsNode& node)
    : node_(node),
      writer_(node.make_writer<rcl_interfaces::msg::LogPubSubType>(topics::kRosout,
                                                                   profiles::kRosoutWriter)) {}

namespace {

// How long a node waits on its way out for a /rosout reader. A secured logger must finish a
// PKI-DH handshake with this node before it can even match, and on a loaded machine that took
// longer than the unsecured budget: a 4 s secured fleet run once lost a planner's lines
// (Fleet.TwoSecuredVessels...). A bad security environment is the node's start-up error, not
// this destructor's, so it counts as unsecured here.
std::chrono::milliseconds exit_flush_budget() {
  try {
    if (SecuritySettings::from_environment().enabled) return std::chrono::milliseconds(5000);
  } catch (const std::exception&) {
  }
  return std::chrono::milliseconds(1000);
}

}  // namespace

RosoutLogger::~RosoutLogger() { flush(exit_flush_budget()); }

void RosoutLogger::flush(std::chrono::milliseconds max_wait) {
  // Every reader that matched has left (at a graph's end the logger goes first): none is
  // coming back in time, and waiting for one only kept a node past usv launch's grace
  // period (5 s secured, Fleet.TwoSecuredVessels under ASan).
  if (writer_.matched() == 0 && writer_.matched_total() > 0) return;
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + max_wait;
  node_.wait_for_matches([this] { return writer_.matched() > 0; }, max_wait,
                         DdsNode::OnStop::kKeepWaiting);
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now());
  if (writer_.matched() > 0 && left.count() > 0) writer_.wait_for_acknowledgments(left);
}

void RosoutLogger::log(LogLevel level, const std::string& message, const char* file,
                       const char* function, unsigned line) {
  std::fprintf(stderr, "[%s] [%s]: %s\n", level_name(level), node_.name().c_str(), message.c_str());
  std::fflush(stderr);
  rcl_interfaces::msg::Log msg;
  msg.stamp(now_msg());
  msg.level(static_cast<std::uint8_t>(level));
  msg.name(node_.name());
  msg.msg(message);
  msg.file(file);
  msg.function(function);
  msg.line(line);
  writer_.write(msg);
}

}  // namespace usv::dds
