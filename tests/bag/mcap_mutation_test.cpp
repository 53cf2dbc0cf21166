// Deterministic mutation testing of the reader: thousands of corrupted variants of small valid
// files, each of which must either read or fail with McapError (never crash, hang, or throw
// anything else). The seed is fixed so a failure reproduces; the failing mutation is printed.
#include <gtest/gtest.h>

#include <random>

#include "bag_test_util.hpp"
#include "usv/bag/bag_tools.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace usv::bag {
namespace {

using testing::read_bytes;
using testing::TempDir;
using testing::write_bytes;
using testing::write_sample;

constexpr std::uint32_t kSeed = 20261213;
constexpr int kMutationsPerBase = 1200;

std::string mutate(std::vector<std::uint8_t>& b, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) {
    return static_cast<std::size_t>(rng() % std::max<std::size_t>(n, 1));
  };
  const int kind = static_cast<int>(rng() % 7);
  const std::size_t at = pick(b.size());
  switch (kind) {
    case 0: {
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int i = 0; i < flips; ++i)
        b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      return "flip bits x" + std::to_string(flips);
    }
    case 1:
      b[at] = static_cast<std::uint8_t>(rng());
      return "set byte " + std::to_string(at);
    case 2: {
      // Plant a length-like value: small, near the file size, or huge.
      const std::uint64_t values[] = {
          0, 1, b.size(), b.size() + 1, ~std::uint64_t{0}, std::uint64_t{1} << 40, rng()};
      const std::uint64_t v = values[rng() % 7];
      for (int i = 0; i < 8 && at + i < b.size(); ++i)
        b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
      return "plant u64 at " + std::to_string(at);
    }
    case 3:
      b.resize(at);
      return "truncate to " + std::to_string(at);
    case 4: {
      const std::size_t n = 1 + pick(16);
      std::vector<std::uint8_t> junk(n);
      for (auto& x : junk) x = static_cast<std::uint8_t>(rng());
      b.insert(b.begin() + static_cast<long>(at), junk.begin(), junk.end());
      return "insert " + std::to_string(n) + " at " + std::to_string(at);
    }
    case 5: {
      const std::size_t n = std::min(b.size() - at, 1 + pick(64));
      b.erase(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(at + n));
      return "erase " + std::to_string(n) + " at " + std::to_string(at);
    }
    default: {
      const std::size_t from = pick(b.size());
      const std::size_t n = std::min({b.size() - from, b.size() - at, 1 + pick(128)});
      std::copy(b.begin() + static_cast<long>(from), b.begin() + static_cast<long>(from + n),
                b.begin() + static_cast<long>(at));
      return "copy " + std::to_string(n) + " from " + std::to_string(from) + " to " +
             std::to_string(at);
    }
  }
}

void exercise(const std::string& path) {
  ReaderOptions options;
  options.max_chunk_uncompressed_size = 1 << 20;
  for (const bool linear : {false, true}) {
    options.force_linear_scan = linear;
    McapReader reader(path, options);
    reader.read_messages({}, ReadOrder::kLogTime);
    MessageFilter filter;
    filter.topics = {"/usv/cmd"};
    filter.start_time = 1'000'010'000ull;
    reader.read_messages(filter, ReadOrder::kFile);
    reader.read_metadata();
    reader.read_attachments();
  }
}

TEST(McapMutation, EveryMutatedFileReadsOrFailsWithMcapError) {
  TempDir dir;
  std::mt19937_64 rng(kSeed);
  int errors = 0;
  int successes = 0;
  for (const Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    WriterOptions options;
    options.compression = c;
    options.chunk_size = 256;
    const std::string base_path = dir.file("base.mcap");
    write_sample(base_path, options, 30);
    std::vector<std::uint8_t> base = read_bytes(base_path);
    // A second base with metadata and an attachment, so their parsers get mutated input too.
    if (c == Compression::kZstd) {
      McapWriter w(base_path, options);
      w.add_metadata({"run", {{"seed", "1"}}});
      const std::uint16_t ch = w.add_channel(0, "/usv/cmd", "cdr");
      const std::uint8_t payload[4] = {1, 2, 3, 4};
      w.write(ch, 1'000'020'000ull, 0, payload, sizeof(payload));
      w.add_attachment({1, 2, "a.txt", "text/plain", {'h', 'i'}});
      w.close();
      const std::vector<std::uint8_t> second = read_bytes(base_path);
      if (rng() % 2 == 0) base = second;
    }
    const std::string path = dir.file("mutant.mcap");
    for (int i = 0; i < kMutationsPerBase; ++i) {
      std::vector<std::uint8_t> bytes = base;
      std::string what = mutate(bytes, rng);
      if (rng() % 4 == 0) what += ", " + mutate(bytes, rng);
      write_bytes(path, bytes);
      try {
        exercise(path);
        if (i % 10 == 0) info(path);
        ++successes;
      } catch (const McapError&) {
        ++errors;
      } catch (const std::exception& e) {
        FAIL() << "compression '" << to_string(c) << "' mutation " << i << " (" << what
               << ") threw a non-McapError: " << e.what();
      }
    }
  }
  // Both outcomes must occur, or the mutations are not reaching the parser.
  EXPECT_GT(errors, 100);
  EXPECT_GT(successes, 100);
  std::printf("mutations: %d read, %d McapError\n", successes, errors);
}

}  // namespace
}  // namespace usv::bag
