// usv bag: record DDS topics into MCAP files, inspect, recover and play them back, in the
// manner of `ros2 bag` (design: common/bag/README.md).
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>

#include "commands.hpp"
#include "usv/bag/bag_convert.hpp"
#include "usv/bag/bag_tools.hpp"
#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_writer.hpp"
#include "usv/bag/player.hpp"
#include "usv/bag/recorder.hpp"
#include "usv/cli/args.hpp"
#include "usv/dds/domain.hpp"
#include "usv/dds/shutdown.hpp"
#include "usv/names/names.hpp"

namespace usv::tools {

namespace {

// A topic expression (record's and play's -e, -x), checked before any DDS entity: an
// ECMAScript regex, searched in the DDS and the ROS name.
std::string regex_option(const cli::ArgParser& args, const std::string& name) {
  const std::string value = args.get_optional(name).value_or("");
  try {
    if (!value.empty()) (void)std::regex(value, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    args.fail(name + " " + value + ": not a regular expression (" + e.what() + ")");
  }
  return value;
}

// --compression of record and convert.
bag::Compression compression_option(const cli::ArgParser& args) {
  const std::string c = args.get("--compression");
  if (c == "zstd") return bag::Compression::kZstd;
  if (c == "lz4") return bag::Compression::kLz4;
  if (c == "none") return bag::Compression::kNone;
  args.fail("--compression: expected zstd, lz4 or none, got \"" + c + "\"");
}

// Waits and timeouts, in seconds: at most a day; split durations at most 30 days. Beyond ~292
// years they overflow the clocks' nanoseconds (--delay 1e300 did not wait at all).
constexpr double kMaxSeconds = 86'400;
// A stretch of a recording (--playback-duration): up to 1e9 s, 31 years, inside the clocks' 292.
constexpr double kMaxBagSeconds = 1e9;
constexpr double kMaxSplitSeconds = 30 * 86'400;

std::string format_time(bag::Timestamp t) {
  const std::time_t secs = static_cast<std::time_t>(t / 1000000000ull);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  std::ostringstream out;
  out << buf << "." << std::setw(3) << std::setfill('0') << (t / 1000000ull) % 1000 << " UTC ("
      << t / 1000000000ull << "." << std::setw(9) << std::setfill('0') << t % 1000000000ull << ")";
  return out.str();
}

std::string format_bytes(std::uint64_t n) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  if (n >= (1ull << 30))
    out << static_cast<double>(n) / (1ull << 30) << " GiB";
  else if (n >= (1ull << 20))
    out << static_cast<double>(n) / (1ull << 20) << " MiB";
  else if (n >= (1ull << 10))
    out << static_cast<double>(n) / (1ull << 10) << " KiB";
  else
    out << n << " B";
  return out.str();
}

void print_info(const bag::BagInfo& i) {
  std::cout << "Files:             " << i.path << "\n"
            << "Bag size:          " << format_bytes(i.file_size) << "\n"
            << "Storage id:        mcap\n"
            << "Complete:          "
            << (i.complete
                    ? "yes (summary and footer)"
                    : "no (no summary: read by scanning; " + std::to_string(i.unreadable_bytes) +
                          " unreadable bytes at the end; `usv bag recover` rewrites it)")
            << "\n"
            << "Duration:          " << std::fixed << std::setprecision(3)
            << static_cast<double>(i.duration) / 1e9 << " s\n"
            << "Start:             " << format_time(i.start_time) << "\n"
            << "End:               " << format_time(i.end_time) << "\n"
            << "Messages:          " << i.message_count << "\n"
            << "Chunks:            " << i.chunk_count;
  for (const auto& [c, n] : i.chunks_by_compression)
    std::cout << "  " << (c.empty() ? "none" : c) << ": " << n;
  std::cout << "\nCompression:       " << format_bytes(i.compressed_bytes) << " stored, "
            << format_bytes(i.uncompressed_bytes) << " uncompressed\n"
            << "Topic information:\n";
  for (const auto& c : i.channels) {
    std::string qos;
    if (auto q = bag::read_qos(c.metadata)) {
      qos =
          std::string(q->reliability == bag::Reliability::kReliable ? "reliable" : "best_effort") +
          ", " + (q->durability == bag::Durability::kVolatile ? "volatile" : "transient_local");
    }
    std::cout << "  Topic: " << c.topic
              << " | Type: " << (c.schema_name.empty() ? "(no schema)" : c.schema_name)
              << " | Count: " << c.message_count << " | Size: " << format_bytes(c.byte_size)
              << " | Serialization: " << c.message_encoding << " | Schema encoding: "
              << (c.schema_encoding.empty() ? "(none)" : c.schema_encoding);
    if (!qos.empty()) std::cout << " | QoS: " << qos;
    std::cout << "\n";
  }
}

int bag_info(const Args& argv) {
  cli::ArgParser args("usv bag info",
                      "Summarises a recording (a file, or a folder of split files).");
  args.positional("BAG", "an .mcap file or a recording folder");
  args.parse(argv);
  const auto files = bag::bag_files(args.get("BAG"));
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (k) std::cout << "\n";
    print_info(bag::info(files[k]));
  }
  return 0;
}

int bag_recover(const Args& argv) {
  cli::ArgParser args("usv bag recover",
                      "Rewrites a file cut short (killed recorder) as a complete one.");
  args.positional("FILE", "the .mcap file to recover");
  args.option("-o", "OUT.mcap", "the complete file to write (must not exist)", std::nullopt, true);
  args.parse(argv);
  const std::string out = args.get("-o");
  if (std::FILE* f = std::fopen(out.c_str(), "rb")) {
    std::fclose(f);
    throw std::runtime_error(out + ": output file already exists");
  }
  const auto r = bag::recover(args.get("FILE"), out);
  std::cout << "wrote " << out << ": " << r.messages_kept << " messages in " << r.chunks_kept
            << " chunks" << (r.input_was_complete ? " (the input was complete)" : "") << "; "
            << r.unreadable_bytes << " unreadable bytes dropped"
            << (r.stop_reason.empty() ? "" : " (" + r.stop_reason + ")") << "\n";
  return 0;
}

int bag_convert(const Args& argv) {
  cli::ArgParser args(
      "usv bag convert",
      "Rewrites a recording (a file or a split recording's folder) as one MCAP file, with "
      "other compression or chunks, and only the topics chosen (ros2 bag convert).");
  args.positional("BAG", "an .mcap file or a recording folder");
  args.option("-o", "OUT.mcap", "the file to write (must not exist)", std::nullopt, true);
  args.option("--compression", "zstd|lz4|none", "chunk compression", "zstd");
  args.option("--chunk-size", "BYTES", "close a chunk at this size", "1048576");
  args.multi_option("--topics", "TOPIC", "keep only this topic (repeatable)");
  args.option("-e", "REGEX", "keep only topics matching REGEX (beside --topics)");
  args.option("-x", "REGEX", "leave out topics matching REGEX");
  args.option(
      "--start-offset", "S",
      "skip this many seconds of the recording (each latched topic's last sample before is kept)",
      "0");
  args.option("--duration", "S", "keep this many seconds from the offset (default: to the end)");
  args.parse(argv);
  bag::ConvertOptions o;
  o.start_offset_s = args.get_double_in("--start-offset", 0, kMaxBagSeconds);
  if (args.has("--duration")) o.duration_s = args.get_double_in("--duration", 0, kMaxBagSeconds);
  o.files = bag::bag_files(args.get("BAG"));
  o.output = *args.get_output_file("-o");
  if (std::filesystem::exists(o.output))
    args.fail("-o " + o.output + ": exists; convert writes a new file");
  o.compression = compression_option(args);
  o.chunk_size = static_cast<std::uint64_t>(
      args.get_int_between("--chunk-size", 1, static_cast<long long>(bag::kMaxChunkSize)));
  o.topics = args.get_all("--topics");
  o.include_regex = regex_option(args, "-e");
  o.exclude_regex = regex_option(args, "-x");
  const auto r = bag::convert(o);
  std::cout << "wrote " << o.output << ": " << r.messages << " messages on " << r.topics
            << " topics from " << o.files.size() << " file(s), " << args.get("--compression")
            << " chunks";
  if (r.latched_kept)
    std::cout << " (" << r.latched_kept << " latched samples from before the offset among them)";
  if (r.skipped_repeats)
    std::cout << "; " << r.skipped_repeats << " repeated latched samples of split files left out";
  std::cout << "\n";
  return 0;
}

int bag_record(const Args& argv) {
  cli::ArgParser args("usv bag record",
                      "Records DDS topics, discovered at run time, into MCAP files.");
  args.flag("-a", "record every topic, including ones that appear later");
  args.rest("TOPIC", "topics to record (/usv/state or rt/usv/state)");
  args.option("-e", "REGEX", "also record topics matching REGEX");
  args.option("-x", "REGEX", "do not record topics matching REGEX");
  args.option("-o", "OUT", "output folder (must not exist): OUT/OUT_0.mcap ... and metadata.yaml",
              std::nullopt, true);
  args.option("--max-bag-size", "BYTES", "start a new file after this many bytes (0: never)", "0");
  args.option("--max-bag-duration", "S", "start a new file after this many seconds (0: never)",
              "0");
  args.option("--compression", "zstd|lz4|none", "chunk compression", "zstd");
  args.option("--chunk-size", "BYTES",
              "close a chunk at this size; a crash loses at most one chunk", "1048576");
  args.option("--schema-encoding", "ros2msg|omgidl",
              "ros2msg: files as rosbag2 writes them (ros2 bag, Foxglove); omgidl: IDL schemas",
              "ros2msg");
  args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
  args.parse(argv);

  bag::RecorderOptions o;
  const std::string encoding = args.get("--schema-encoding");
  const auto schema_encoding = bag::parse_schema_encoding(encoding);
  if (!schema_encoding)
    args.fail("--schema-encoding: expected ros2msg or omgidl, got \"" + encoding + "\"");
  o.schema_encoding = *schema_encoding;
  o.chunk_size = static_cast<std::uint64_t>(
      args.get_int_between("--chunk-size", 1, static_cast<long long>(bag::kMaxChunkSize)));
  o.output = args.get("-o");
  o.all_topics = args.flag_set("-a");
  o.topics = args.rest_values();
  o.include_regex = regex_option(args, "-e");
  o.exclude_regex = regex_option(args, "-x");
  o.max_bag_size = static_cast<std::uint64_t>(args.get_int_at_least("--max-bag-size", 0));
  o.max_bag_duration_s = args.get_double_in("--max-bag-duration", 0, kMaxSplitSeconds);
  o.compression = compression_option(args);
  if (!o.all_topics && o.topics.empty() && o.include_regex.empty())
    args.fail("give -a, topics or -e REGEX");
  o.domain_id = dds::resolve_domain_id(args.get_optional("--domain"));

  dds::block_shutdown_signals();
  bag::Recorder recorder(o);
  const auto stop_on_signal = dds::on_shutdown([&recorder] { recorder.stop(); });
  std::cout << "recording to " << o.output << " on domain " << o.domain_id << " (Ctrl-C to stop)"
            << std::endl;
  recorder.run();
  const auto s = recorder.summary();
  std::cout << "recorded " << s.messages << " messages on " << s.topics.size() << " topics into "
            << s.files.size() << " file(s); lost " << s.lost << "\n";
  for (const auto& t : s.topics) {
    std::cout << "  " << t.topic << " [" << t.dds_type_name << (t.has_schema ? "" : ", no schema")
              << "] " << t.messages << " msgs, " << format_bytes(t.bytes) << ", lost " << t.lost
              << ", rejected " << t.rejected << ", sequence gaps " << t.sequence_gaps << "\n";
  }
  std::cout << s.peers << "\n";
  return 0;
}

int bag_play(const Args& argv) {
  cli::ArgParser args("usv bag play", "Republishes a recording under its recorded types and QoS.");
  args.positional("BAG", "an .mcap file or a recording folder");
  args.option("--rate", "R", "playback speed factor", "1");
  args.flag("--loop", "play again from the start when done");
  args.multi_option("--topics", "TOPIC", "play only this topic (repeatable)");
  args.option("-e", "REGEX", "play only topics matching REGEX (beside --topics)");
  args.option("-x", "REGEX", "do not play topics matching REGEX");
  args.option("--start-offset", "S", "start this many seconds into the recording", "0");
  args.option("--playback-duration", "S",
              "play only this many seconds of the recording from the offset (default: to the end)");
  args.multi_option("--remap", "FROM:=TO",
                    "play the recorded topic FROM on TO, as rosbag2's --remap (repeatable)");
  args.flag("--clock", "publish rosgraph_msgs/Clock with the playback time on /clock");
  args.option("--clock-rate", "HZ", "how often --clock publishes", "40");
  args.option("--delay", "S", "wait this long after creating the writers", "0");
  args.multi_option("--wait-for-match", "TOPIC",
                    "first wait until TOPIC has a subscriber (repeatable)");
  args.option("--wait-timeout", "S", "how long --wait-for-match waits", "10");
  args.option("--discovery-settle", "S",
              "before publishing, wait until discovery has been quiet this long and every "
              "discovered reader has matched",
              "1");
  args.option("--discovery-timeout", "S", "at most this long (then a warning, and play)", "10");
  args.flag("--no-wait-for-acks",
            "exit without waiting for reliable readers to acknowledge every sample");
  args.option("--ack-timeout", "S",
              "how long to wait for the acknowledgements (exit 1 if some are missing)", "10");
  args.option("--domain", "ID", "DDS domain (default: ROS_DOMAIN_ID, else 0)");
  args.flag("--no-progress",
            "no progress line on stderr (rosbag2's: bag time, seconds played of the total)");
  args.parse(argv);

  bag::PlayerOptions o;
  o.files = bag::bag_files(args.get("BAG"));
  o.rate = args.get_double("--rate");
  if (!(o.rate >= bag::kMinRate && o.rate <= bag::kMaxRate))
    args.fail("--rate: expected a speed factor from 1e-06 to 1e+06, got " + args.get("--rate"));
  o.loop = args.flag_set("--loop");
  for (const auto& t : args.get_all("--topics")) o.topics.insert(t);
  o.include_regex = regex_option(args, "-e");
  o.exclude_regex = regex_option(args, "-x");
  o.start_offset_s = args.get_double("--start-offset");
  if (o.start_offset_s < 0) args.fail("--start-offset: expected >= 0");
  if (args.has("--playback-duration"))
    o.playback_duration_s = args.get_double_in("--playback-duration", 0, kMaxBagSeconds);
  for (const auto& rule : args.get_all("--remap")) {
    try {
      const auto r = names::parse_remap(rule);
      if (!o.remap.emplace(r.from, r.to).second)
        args.fail("--remap: " + r.from + " is remapped twice");
    } catch (const names::NameError& e) {
      args.fail(std::string("--remap: ") + e.what());
    }
  }
  o.clock = args.flag_set("--clock");
  o.clock_hz = args.get_double_in("--clock-rate", bag::kMinClockHz, bag::kMaxClockHz);
  o.delay_s = args.get_double_in("--delay", 0, kMaxSeconds);
  o.wait_for_match = args.get_all("--wait-for-match");
  o.wait_timeout_s = args.get_double_in("--wait-timeout", 0, kMaxSeconds);
  o.discovery_settle_s = args.get_double_in("--discovery-settle", 0, kMaxSeconds);
  o.discovery_timeout_s = args.get_double_in("--discovery-timeout", 0, kMaxSeconds);
  o.wait_for_acks = !args.flag_set("--no-wait-for-acks");
  o.ack_timeout_s = args.get_double_in("--ack-timeout", 0, kMaxSeconds);
  o.domain_id = dds::resolve_domain_id(args.get_optional("--domain"));
  bag::PlaybackProgressLine progress(stderr);
  if (!args.flag_set("--no-progress"))
    o.on_progress = [&progress](const bag::PlayProgress& p) { progress.update(p); };

  dds::block_shutdown_signals();
  bag::Player player(o);
  const auto stop_on_signal = dds::on_shutdown([&player] { player.stop(); });
  const bool matched = player.run();
  progress.end();  // a stopped pass's line ends as [STOPPED]
  if (!matched) {
    std::cerr << "usv bag play: no subscriber matched the --wait-for-match topics within "
              << o.wait_timeout_s << " s\n";
    return 1;
  }
  const auto& s = player.stats();
  if (s.nothing_to_loop) {
    std::cerr << "usv bag play: error: --loop: nothing to loop: the playback window of "
              << o.files.front() << (o.files.size() > 1 ? " (and the files after it)" : "")
              << " holds no message of the played topics (start offset " << o.start_offset_s
              << " s, playback duration "
              << (o.playback_duration_s >= 0 ? std::to_string(o.playback_duration_s) + " s"
                                             : std::string("all"))
              << "); played once\n";
    return 1;
  }
  for (const auto& [topic, n] : s.unmatched_at_start) {
    std::cerr << "usv bag play: warning: " << topic << ": " << n
              << " discovered reader(s) had not matched after " << o.discovery_timeout_s
              << " s; played without them\n";
  }
  for (const auto& [topic, n] : s.failed_by_topic) {
    std::cerr << "usv bag play: " << topic << ": " << n
              << " sample(s) not published (the writer's history stayed full of unacknowledged "
                 "samples)\n";
  }
  for (const auto& u : s.unacknowledged) {
    std::cerr << "usv bag play: " << u.topic << ": of " << u.written
              << " samples written, not every one was acknowledged by its " << u.readers
              << " matched reader(s) within " << o.ack_timeout_s << " s\n";
  }
  std::cout << "published " << s.published << " messages (" << s.latched_primed
            << " latched from before the offset), " << s.failed << " failed; discovery settle "
            << std::setprecision(3) << s.settle_s << " s; timing error mean "
            << s.mean_abs_timing_error_s * 1e3 << " ms, max " << s.max_abs_timing_error_s * 1e3
            << " ms\n";
  return s.failed || !s.unacknowledged.empty() ? 1 : 0;
}

}  // namespace

int run_bag(const Args& args) {
  static const char* usage =
      "usage: usv bag SUBVERB [options]   (usv bag SUBVERB --help for each)\n\n"
      "subverbs:\n"
      "  record   record DDS topics into MCAP files\n"
      "  info     summarise a recording (works without a summary)\n"
      "  play     republish a recording under its types and QoS\n"
      "  recover  rewrite a file cut short as a complete one\n"
      "  convert  rewrite a recording as one file: compression, chunks, topics\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "record") return bag_record(rest);
  if (args[0] == "info") return bag_info(rest);
  if (args[0] == "play") return bag_play(rest);
  if (args[0] == "recover") return bag_recover(rest);
  if (args[0] == "convert") return bag_convert(rest);
  std::cerr << "usv bag: unknown subverb \"" << args[0] << "\"\n" << usage;
  return 2;
}

}  // namespace usv::tools
