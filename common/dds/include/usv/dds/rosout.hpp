#pragma once
// A node's log: each line goes to stderr and, as rcl_interfaces/Log, to /rosout,
// where the logger node (or any ROS 2 tool) collects it.
#include <chrono>
#include <string>

#include "rcl_interfaces/msg/LogPubSubTypes.h"
#include "usv/dds/node.hpp"

namespace usv::dds {

enum class LogLevel : std::uint8_t { kDebug = 10, kInfo = 20, kWarn = 30, kError = 40, kFatal = 50 };
const char* level_name(LogLevel level);

class RosoutLogger {
 public:
  explicit RosoutLogger(DdsNode& node);
  // Flushes (below) with the default wait. Declare it after its node, so it goes first.
  ~RosoutLogger();
  RosoutLogger(const RosoutLogger&) = delete;
  RosoutLogger& operator=(const RosoutLogger&) = delete;
  void log(LogLevel level, const std::string& message, const char* file = "",
           const char* function = "", unsigned line = 0);
  void info(const std::string& m) { log(LogLevel::kInfo, m); }
  void warn(const std::string& m) { log(LogLevel::kWarn, m); }
  void error(const std::string& m) { log(LogLevel::kError, m); }

  // Waits, at most `max_wait`, until a /rosout reader has matched and acknowledged every
  // line, even after the node's stop(). A node of a short run can end before the logger
  // has even discovered it, and the transient-local history that would reach a late
  // logger ends with the writer. With no reader anywhere it costs the whole wait, once,
  // on the way out; when readers had matched and all have left, it returns at once. On the node's own thread (it waits on the node's WaitSet). The destructor
  // flushes with 1 s, or 5 s when ROS_SECURITY_ENABLE=true (the logger's handshake comes first).
  void flush(std::chrono::milliseconds max_wait = std::chrono::milliseconds(1000));

 private:
  DdsNode& node_;
  Writer<rcl_interfaces::msg::LogPubSubType> writer_;
};

}  // namespace usv::dds
