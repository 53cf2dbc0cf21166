#include "recording_harness.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sensor_msgs/msg/NavSatFixPubSubTypes.h"
#include "support/test_domain.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/dds/topic_names.hpp"
#include "usv/graph/episode_assembler.hpp"
#include "usv_msgs/msg/EpisodeEventPubSubTypes.h"
#include "usv_msgs/msg/UsvStatePubSubTypes.h"

namespace usv::testing {

namespace fs = std::filesystem;

std::string bin_dir() { return USV_BIN_DIR; }

int unique_domain(int offset) { return claim_domain(offset); }

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const fs::path& log_file) {
  process::SpawnOptions o;
  o.output = process::SpawnOptions::Output::kAppendToFile;
  o.output_file = log_file;
  child_ = process::spawn(argv, o);
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto status = child_.wait_for(timeout);
  return status ? status->shell_code() : -1;
}

int run_command(const std::vector<std::string>& argv, std::string* output,
                std::chrono::milliseconds timeout) {
  char tmpl[] = "/tmp/usv_cmd_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd >= 0) close(fd);
  int status;
  {
    ChildProcess p(argv, tmpl);
    status = p.wait(timeout);
  }
  if (output) {
    std::ifstream in(tmpl);
    output->append(std::istreambuf_iterator<char>(in), {});
  }
  unlink(tmpl);
  return status;
}

fs::path write_demo_launch_file(const fs::path& folder, double planner_delay_s,
                                const std::string& planner, bool publish_belief) {
  const std::string share = USV_SOURCE_DIR;
  const std::string scenario = share + "/config/scenarios/zhoushan_random.yaml";
  const fs::path path = folder / "recorded_demo.yaml";
  std::ofstream out(path);
  out << "# config/launch/demo.yaml with the planner started " << planner_delay_s << " s late.\n"
      << "arguments:\n"
      << "  episodes: {default: \"3\", description: episodes}\n"
      << "  seed: {default: \"1\", description: seed}\n"
      << "nodes:\n"
      << "  - name: chart\n    executable: usv_chart_node\n"
      << "    args: [--chart, \"" << share
      << "/config/charts/zhoushan.yaml\"]\n    required: false\n"
      << "  - name: logger\n    executable: usv_logger_node\n"
      << "    args: [--out, \"$(out)\", --scenario, \"" << scenario << "\"]\n    required: false\n"
      << "  - name: planner\n    executable: bash\n"
      << "    args: [-c, 'sleep " << planner_delay_s
      << " && exec \"$0\" \"$@\"', \"$(bin)/usv_planner_node\", "
      << "--planner-config, \"" << share << "/config/planners/" << planner
      << ".yaml\", --scenario, \"" << scenario << "\", --wait-for-readers, \"2\", --publish-belief, \""
      << (publish_belief ? "true" : "false") << "\"]\n    required: false\n"
      << "  - name: simulator\n    executable: usv_radar_sim_node\n"
      << "    args: [--scenario, \"" << scenario
      << "\", --episodes, \"$(arg episodes)\", --seed, \"$(arg seed)\", "
      << "--wait-for-logger, --wait-for-readers, \"2\"]\n";
  return path;
}

namespace {
std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

namespace {

RecordedRun record_launch_once(const fs::path& work, const fs::path& launch_file,
                               const std::vector<std::string>& launch_args, int domain,
                               std::chrono::seconds timeout,
                               const std::vector<std::string>& record_args) {
  RecordedRun run;
  run.bag = work / "bag";
  run.out_dir = work / "live";
  const fs::path record_log = work / "record.log";
  const fs::path launch_log = work / "launch.log";
  std::vector<std::string> record = {
      bin_dir() + "/usv",    "bag", "record", "-a", "-o", run.bag.string(), "--domain",
      std::to_string(domain)};
  record.insert(record.end(), record_args.begin(), record_args.end());
  ChildProcess recorder(record, record_log);
  const fs::path first_file = run.bag / "bag_0.mcap";
  for (int i = 0; i < 500 && !fs::exists(first_file) && recorder.running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::vector<std::string> argv = {bin_dir() + "/usv",   "launch",   launch_file.string(),  "--out",
                                   run.out_dir.string(), "--domain", std::to_string(domain)};
  argv.insert(argv.end(), launch_args.begin(), launch_args.end());
  {
    ChildProcess launch(argv, launch_log);
    run.launch_status = launch.wait(timeout);
  }
  // Let the last acknowledgements and the recorder's final take happen.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  recorder.signal(SIGINT);
  run.record_status = recorder.wait(std::chrono::seconds(15));
  run.record_log = read_text(record_log);
  run.launch_log = read_text(launch_log);
  return run;
}

// The first line of a node's stall report (dds::PeerWatch::report: "peers N announced"), which
// a node prints only while it waits for a match; empty when there is none.
std::string stall_report(const std::string& log) {
  const auto at = log.find(" announced");
  if (at == std::string::npos) return "";
  const auto begin = log.rfind('\n', at);
  const auto end = log.find('\n', at);
  return log.substr(begin == std::string::npos ? 0 : begin + 1,
                    end == std::string::npos ? std::string::npos : end - begin - 1);
}

}  // namespace

RecordedRun record_launch(const fs::path& work, const fs::path& launch_file,
                          const std::vector<std::string>& launch_args, int domain,
                          std::chrono::seconds timeout,
                          const std::vector<std::string>& record_args) {
  RecordedRun run =
      record_launch_once(work, launch_file, launch_args, domain, timeout, record_args);
  // A graph whose nodes never found each other: Fast DDS 2.9 discovery now and then leaves a
  // participant hearing only some of its peers for minutes (seen once in CI, unsecured; the
  // secured graph test retries its handshake stall the same way). Once more, on a fresh
  // domain, in a folder of its own; a graph that cannot start at all fails both times.
  if (const std::string stall = stall_report(run.launch_log);
      run.launch_status != 0 && !stall.empty()) {
    std::cerr << "record_launch: the launch failed (status " << run.launch_status
              << ") with nodes still waiting for their peers (\"" << stall
              << "\"); once more on a fresh domain (its log: " << (work / "launch.log").string()
              << ")\n";
    fs::create_directories(work / "second_try");
    run = record_launch_once(work / "second_try", launch_file, launch_args,
                             claim_domain(100000 + domain), timeout, record_args);
  }
  return run;
}

std::size_t Recording::count(const std::string& topic) const {
  const auto it = messages.find(topic);
  return it == messages.end() ? 0 : it->second.size();
}

namespace {
template <class PubSubType>
typename PubSubType::type decode(const bag::Message& m) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  typename PubSubType::type out;
  if (!type.deserialize(&payload, &out))
    throw std::runtime_error(std::string("cannot decode a ") + type.getName());
  return out;
}
}  // namespace

Recording load_recording(const fs::path& bag) {
  Recording rec;
  bag::Timestamp previous_end = 0;
  for (const auto& file : bag::bag_files(bag.string())) {
    bag::McapReader reader(file);
    for (const auto& [id, c] : reader.channels()) {
      const auto s = reader.schemas().find(c.schema_id);
      const std::string topic = usv::dds::ros_topic_name(c.topic);
      rec.types[topic] = s == reader.schemas().end() ? "" : s->second.name;
      rec.encodings[topic] = s == reader.schemas().end() ? "" : s->second.encoding;
    }
    bag::Timestamp end = previous_end;
    bag::MessageFilter filter;
    // A split file starts with copies of the latched samples of the one before.
    filter.start_time = previous_end ? previous_end + 1 : 0;
    reader.for_each_message(filter, bag::ReadOrder::kLogTime,
                            [&](const bag::Channel& c, const bag::Message& m) {
                              rec.messages[usv::dds::ros_topic_name(c.topic)].push_back(m);
                              end = std::max(end, m.log_time);
                            });
    previous_end = end;
  }
  graph::EpisodeAssembler assembler;
  for (const auto& m : rec.messages["/usv/episode"]) {
    rec.events.push_back(decode<usv_msgs::msg::EpisodeEventPubSubType>(m));
    if (auto done = assembler.add(rec.events.back())) rec.episodes.push_back(*done);
  }
  rec.event_step_gaps = assembler.gaps();
  std::map<std::uint32_t, std::uint32_t> next_step;
  for (const auto& m : rec.messages["/usv/fix"])
    rec.fixes.push_back(decode<sensor_msgs::msg::NavSatFixPubSubType>(m));
  for (const auto& m : rec.messages["/usv/state"]) {
    rec.states.push_back(decode<usv_msgs::msg::UsvStatePubSubType>(m));
    const auto& s = rec.states.back();
    auto& expected = next_step[s.episode()];
    if (s.step() != expected) ++rec.state_step_gaps;
    expected = s.step() + 1;
  }
  return rec;
}

}  // namespace usv::testing
