// `usv bag info/play/recover/record` on bad input: a clear one-line error naming the file and
// the problem, and a non-zero exit status; never a crash.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "bag_test_util.hpp"
#include "integration/recording_harness.hpp"
#include "support/test_domain.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace {

using usv::bag::testing::read_bytes;
using usv::bag::testing::TempDir;
using usv::testing::run_command;

const std::string kUsv = usv::testing::bin_dir() + "/usv";

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

std::string good_file(const TempDir& dir, usv::bag::Compression compression) {
  const std::string path =
      dir.file(std::string("good_") + std::string(usv::bag::to_string(compression)) + ".mcap");
  usv::bag::WriterOptions o;
  o.compression = compression;
  usv::bag::McapWriter w(path, o);
  const auto schema =
      w.add_schema("pkg::msg::M", "omgidl",
                   std::string("module pkg { module msg { struct M { uint32 a; }; }; };"));
  usv::bag::KeyValueMap md = {{"dds_type_name", "pkg::msg::dds_::M_"}};
  const auto ch = w.add_channel(schema, "rt/m", "cdr", md);
  for (std::uint32_t i = 0; i < 50; ++i) {
    const std::uint8_t data[8] = {0, 1, 0, 0, static_cast<std::uint8_t>(i), 0, 0, 0};
    w.write(ch, 1000 + i * 1000, 1000 + i * 1000, data, sizeof data);
  }
  w.close();
  return path;
}

std::uint64_t le64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}

// Offset of the first Chunk record (its opcode byte).
std::size_t first_chunk(const std::vector<std::uint8_t>& b) {
  std::size_t pos = 8;
  while (pos + 9 <= b.size()) {
    if (b[pos] == 0x06) return pos;
    pos += 9 + le64(b, pos + 1);
  }
  throw std::runtime_error("no chunk");
}

struct Result {
  int status;
  std::string output;
};

Result usv_bag_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kUsv, "bag"};
  argv.insert(argv.end(), args.begin(), args.end());
  Result r;
  r.status = run_command(argv, &r.output, std::chrono::seconds(30));
  return r;
}

void expect_clear_error(const Result& r, const std::string& file, const std::string& problem) {
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("error:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(problem), std::string::npos) << r.output;
}

}  // namespace

TEST(BagCli, InfoPlayAndRecoverRejectAFileWithTheWrongMagic) {
  TempDir dir;
  auto b = read_bytes(good_file(dir, usv::bag::Compression::kNone));
  b[1] = 'X';
  const std::string bad = dir.file("magic.mcap");
  write_bytes(bad, b);
  expect_clear_error(usv_bag_cli({"info", bad}), bad, "magic");
  expect_clear_error(usv_bag_cli({"play", bad, "--domain", "3"}), bad, "magic");
  expect_clear_error(usv_bag_cli({"recover", bad, "-o", dir.file("out.mcap")}), bad, "magic");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.mcap")));
}

TEST(BagCli, InfoPlayAndRecoverRejectAFileCutInsideItsHeader) {
  TempDir dir;
  auto b = read_bytes(good_file(dir, usv::bag::Compression::kNone));
  b.resize(12);
  const std::string bad = dir.file("short.mcap");
  write_bytes(bad, b);
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"info", bad},
                                             {"play", bad, "--domain", "3"},
                                             {"recover", bad, "-o", dir.file("out.mcap")}}) {
    const Result r = usv_bag_cli(args);
    EXPECT_EQ(r.status, 1) << args[0] << ": " << r.output;
    EXPECT_NE(r.output.find(bad), std::string::npos) << r.output;
  }
}

TEST(BagCli, PlayAndRecoverRejectAChunkWithABadCrc) {
  TempDir dir;
  auto b = read_bytes(good_file(dir, usv::bag::Compression::kNone));
  const std::size_t chunk = first_chunk(b);
  b[chunk + 9 + le64(b, chunk + 1) - 1] ^= 0xFF;  // last byte of the chunk's records
  const std::string bad = dir.file("crc.mcap");
  write_bytes(bad, b);
  expect_clear_error(usv_bag_cli({"play", bad, "--domain", "3"}), bad, "CRC");
  expect_clear_error(usv_bag_cli({"recover", bad, "-o", dir.file("out.mcap")}), bad, "CRC");
}

TEST(BagCli, PlayAndRecoverRejectAChunkWhoseRecordsRunPastItsEnd) {
  TempDir dir;
  auto b = read_bytes(good_file(dir, usv::bag::Compression::kNone));
  const std::size_t chunk = first_chunk(b);
  // Chunk body: start u64, end u64, uncompressed size u64, crc u32, compression (u32 + ""),
  // then the records' length u64.
  const std::size_t records_length = chunk + 9 + 8 + 8 + 8 + 4 + 4;
  const std::uint64_t huge = 1ull << 40;
  std::memcpy(b.data() + records_length, &huge, 8);
  const std::string bad = dir.file("past_end.mcap");
  write_bytes(bad, b);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"play", bad, "--domain", "3"}, {"recover", bad, "-o", dir.file("out.mcap")}}) {
    const Result r = usv_bag_cli(args);
    EXPECT_EQ(r.status, 1) << args[0] << ": " << r.output;
    EXPECT_NE(r.output.find(bad), std::string::npos) << r.output;
  }
}

TEST(BagCli, PlayAndRecoverRejectAnUnknownCompression) {
  TempDir dir;
  auto b = read_bytes(good_file(dir, usv::bag::Compression::kLz4));
  const std::size_t chunk = first_chunk(b);
  const std::size_t name = chunk + 9 + 8 + 8 + 8 + 4 + 4;
  ASSERT_EQ(std::string(b.begin() + name, b.begin() + name + 3), "lz4");
  b[name] = 'x';
  const std::string bad = dir.file("xz4.mcap");
  write_bytes(bad, b);
  expect_clear_error(usv_bag_cli({"play", bad, "--domain", "3"}), bad, "xz4");
  expect_clear_error(usv_bag_cli({"recover", bad, "-o", dir.file("out.mcap")}), bad, "xz4");
}

TEST(BagCli, InfoOfAMissingFileSaysSo) {
  TempDir dir;
  expect_clear_error(usv_bag_cli({"info", dir.file("nope.mcap")}), dir.file("nope.mcap"),
                     "no such file");
}

TEST(BagCli, RecoverRefusesToOverwriteAnExistingFile) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kZstd);
  expect_clear_error(usv_bag_cli({"recover", good, "-o", good}), good, "already exists");
}

TEST(BagCli, RecordRefusesAnOutputPathThatExists) {
  TempDir dir;
  const std::string existing = dir.file("rec");
  std::filesystem::create_directories(existing);
  expect_clear_error(usv_bag_cli({"record", "-a", "-o", existing, "--domain", "3"}), existing,
                     "already exists");
}

TEST(BagCli, RecordRefusesAnOutputPathThatCannotBeCreated) {
  TempDir dir;
  const std::string file = good_file(dir, usv::bag::Compression::kNone);
  const std::string below_a_file = file + "/rec";
  expect_clear_error(usv_bag_cli({"record", "-a", "-o", below_a_file, "--domain", "3"}),
                     below_a_file, "cannot create");
}

TEST(BagCli, RecordRejectsABadCompressionNameAsAUsageError) {
  TempDir dir;
  const Result r = usv_bag_cli({"record", "-a", "-o", dir.file("rec"), "--compression", "brotli"});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("brotli"), std::string::npos) << r.output;
}

// rosbag2's progress line on stderr (a log here: a line at the first sample and at the end of
// the pass), and none with --no-progress.
TEST(BagCli, PlayShowsWhereItIsUnlessToldNot) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kNone);
  const std::string domain = std::to_string(usv::testing::claim_domain());
  const Result shown = usv_bag_cli({"play", good, "--discovery-settle", "0", "--domain", domain});
  EXPECT_EQ(shown.status, 0) << shown.output;
  EXPECT_NE(shown.output.find("[RUNNING]  Bag Time 0.000001  Duration 0.000/0.000 s\n"),
            std::string::npos)
      << shown.output;
  EXPECT_NE(shown.output.find("[DONE]  Bag Time 0.000050  Duration 0.000/0.000 s\n"),
            std::string::npos)
      << shown.output;
  EXPECT_NE(shown.output.find("published 50 messages"), std::string::npos) << shown.output;
  const Result quiet =
      usv_bag_cli({"play", good, "--discovery-settle", "0", "--domain", domain, "--no-progress"});
  EXPECT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("Bag Time"), std::string::npos) << quiet.output;
  EXPECT_NE(quiet.output.find("published 50 messages"), std::string::npos) << quiet.output;
}

// rosbag2's --playback-duration: from the first message at 1 us, 10 us of the recording are
// the messages at 1..11 us.
TEST(BagCli, PlayPlaysOnlyThePlaybackDuration) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kNone);
  const std::string domain = std::to_string(usv::testing::claim_domain());
  const Result r =
      usv_bag_cli({"play", good, "--discovery-settle", "0", "--domain", domain, "--no-progress",
                   "--playback-duration", "0.00001", "--remap", "rt/m:=/elsewhere/m"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("published 11 messages"), std::string::npos) << r.output;
}

TEST(BagCli, PlayRefusesARemapOrDurationItCannotPlay) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kNone);
  // Two topics, for two remapped onto one name.
  const std::string two = dir.file("two.mcap");
  {
    usv::bag::McapWriter w(two, {});
    const auto schema =
        w.add_schema("pkg::msg::M", "omgidl",
                     std::string("module pkg { module msg { struct M { uint32 a; }; }; };"));
    usv::bag::KeyValueMap md = {{"dds_type_name", "pkg::msg::dds_::M_"}};
    const std::uint8_t data[8] = {0, 1, 0, 0, 7, 0, 0, 0};
    w.write(w.add_channel(schema, "/a", "cdr", md), 1000, 1000, data, sizeof data);
    w.write(w.add_channel(schema, "/b", "cdr", md), 2000, 2000, data, sizeof data);
    w.close();
  }
  const auto usage = [&](const std::vector<std::string>& args, const std::string& problem) {
    std::vector<std::string> argv = {"play"};
    argv.insert(argv.end(), args.begin(), args.end());
    const Result r = usv_bag_cli(argv);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(problem), std::string::npos) << r.output;
  };
  usage({good, "--remap", "m"}, "--remap: ");
  usage({good, "--remap", "rt/m:=/a", "--remap", "rt/m:=/b"}, "--remap: rt/m is remapped twice");
  usage({good, "--playback-duration", "-1"}, "--playback-duration");
  usage({good, "--playback-duration", "nan"}, "--playback-duration");
  const Result missing = usv_bag_cli({"play", good, "--remap", "/n:=/x"});
  expect_clear_error(missing, good, "--remap /n:=/x: /n is not a topic of " + good);
  const Result onto_one = usv_bag_cli({"play", two, "--remap", "/a:=/b"});
  expect_clear_error(onto_one, "--remap", "/a and /b would both be played on /b");
  // --clock writes /clock itself, of another type than the remapped topic.
  const Result onto_clock = usv_bag_cli({"play", two, "--clock", "--remap", "/a:=/clock"});
  expect_clear_error(onto_clock, "--remap",
                     "/a would be played on /clock, which --clock publishes");
}

// --loop over a window with no message in it would replay nothing as fast as the CPU goes,
// forever: it plays once and stops with an error naming the file and the window.
TEST(BagCli, PlayLoopOfAWindowWithoutAMessageStopsWithAnError) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kNone);
  const std::string domain = std::to_string(usv::testing::claim_domain());
  const auto started = std::chrono::steady_clock::now();
  const Result r = usv_bag_cli({"play", good, "--loop", "--start-offset", "1000",
                                "--discovery-settle", "0", "--no-progress", "--domain", domain});
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(20));
  expect_clear_error(r, good, "--loop: nothing to loop");
  EXPECT_NE(r.output.find("start offset 1000 s"), std::string::npos) << r.output;
}

TEST(BagCli, ConvertRefusesWhatItCannotWrite) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kNone);
  const auto usage = [&](const std::vector<std::string>& args, const std::string& problem) {
    std::vector<std::string> argv = {"convert", good};
    argv.insert(argv.end(), args.begin(), args.end());
    const Result r = usv_bag_cli(argv);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(problem), std::string::npos) << r.output;
  };
  usage({"-o", good}, "-o " + good + ": exists; convert writes a new file");
  usage({"-o", dir.path().string()}, "is a folder; expected a file to write");
  usage({"-o", dir.file("c.mcap"), "--compression", "bz2"},
        "--compression: expected zstd, lz4 or none, got \"bz2\"");
  usage({"-o", dir.file("c.mcap"), "--chunk-size", "0"}, "--chunk-size");
  usage({"-o", dir.file("c.mcap"), "-x", "("}, "-x (: not a regular expression");
  usage({"-o", dir.file("c.mcap"), "--start-offset", "-1"},
        "--start-offset: expected a number from 0 to 1e+09, got -1");
  usage({"-o", dir.file("c.mcap"), "--duration", "nan"},
        "--duration: expected a number, got \"nan\"");
  const Result none = usv_bag_cli({"convert", good, "-o", dir.file("c.mcap"), "--topics", "/n"});
  expect_clear_error(
      none, good,
      "nothing to convert: --topics, -e and -x choose none of the topics of " + good + " (/m)");
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.mcap")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.mcap.converting")));
  const Result ok =
      usv_bag_cli({"convert", good, "-o", dir.file("c.mcap"), "--compression", "lz4"});
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("50 messages on 1 topics from 1 file(s), lz4 chunks"), std::string::npos)
      << ok.output;
}

TEST(BagCli, InfoReadsAGoodFile) {
  TempDir dir;
  const std::string good = good_file(dir, usv::bag::Compression::kZstd);
  const Result r = usv_bag_cli({"info", good});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Messages:          50"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Topic: rt/m | Type: pkg::msg::M | Count: 50"), std::string::npos)
      << r.output;
}
