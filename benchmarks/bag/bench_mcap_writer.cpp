// Writer (and read-back) throughput of usv_bag_mcap for 200-byte state-sized messages and
// ~14 kB chart-sized messages, for each chunk compression. Prints figures; asserts nothing.
//
//   bench_mcap_writer [OUT_DIR]   (default: the system temp dir)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace {

using usv::bag::Compression;
using Clock = std::chrono::steady_clock;

// Payloads shaped like the real traffic, since compression ratios depend on content: a state
// message is mostly doubles that change every step; a chart tile is long runs of the same cell
// value with coastline noise. Every message is distinct (generated before timing starts), so
// the compressors cannot profit from repeats a real recording would not have.
std::vector<std::vector<std::uint8_t>> make_payloads(std::size_t size, bool chart, int variants) {
  std::mt19937_64 rng(42);
  std::vector<std::vector<std::uint8_t>> out;
  for (int v = 0; v < variants; ++v) {
    std::vector<std::uint8_t> p(size);
    p[0] = 0x00;
    p[1] = 0x01;
    if (chart) {
      std::uint8_t cell = 0;
      for (std::size_t i = 4; i < size; ++i) {
        if (rng() % 97 == 0) cell = static_cast<std::uint8_t>(rng() % 3 == 0 ? 100 : 0);
        p[i] = cell;
      }
    } else {
      for (std::size_t i = 4; i + 8 <= size; i += 8) {
        const double d = std::uniform_real_distribution<double>(-500, 500)(rng);
        std::memcpy(&p[i], &d, 8);
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

void run(const std::string& dir, const char* label, std::size_t size, bool chart, std::size_t count,
         Compression compression) {
  const auto payloads = make_payloads(size, chart, static_cast<int>(count));
  const std::string path =
      dir + "/bench_" + label + "_" +
      (compression == Compression::kNone ? "none" : std::string(usv::bag::to_string(compression))) +
      ".mcap";
  usv::bag::WriterOptions options;
  options.compression = compression;
  const auto t0 = Clock::now();
  {
    usv::bag::McapWriter writer(path, options);
    const std::uint16_t ch = writer.add_channel(0, "/bench", "cdr");
    for (std::size_t i = 0; i < count; ++i) {
      const auto& p = payloads[i % payloads.size()];
      writer.write(ch, 1'000'000'000ull + i * 1000, 0, p.data(), p.size());
    }
    writer.close();
  }
  const double write_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const double file_mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  const double payload_mb = static_cast<double>(size * count) / 1e6;

  const auto t1 = Clock::now();
  std::size_t read = 0;
  {
    usv::bag::ReaderOptions ro;
    ro.verify_data_crc = false;
    usv::bag::McapReader reader(path, ro);
    reader.for_each_message({}, usv::bag::ReadOrder::kFile,
                            [&](const usv::bag::Channel&, const usv::bag::Message&) { ++read; });
  }
  const double read_s = std::chrono::duration<double>(Clock::now() - t1).count();
  std::printf(
      "%-6s %6zu B x %7zu  %-5s  write %9.0f msg/s %7.1f MB/s | file %6.1f MB (%5.1f%%) | read "
      "%9.0f msg/s %7.1f MB/s\n",
      label, size, count,
      compression == Compression::kNone ? "none"
                                        : std::string(usv::bag::to_string(compression)).c_str(),
      static_cast<double>(count) / write_s, payload_mb / write_s, file_mb,
      100.0 * file_mb / payload_mb, static_cast<double>(read) / read_s, payload_mb / read_s);
  std::filesystem::remove(path);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::filesystem::temp_directory_path().string();
  std::printf("MCAP writer throughput, 1 MiB chunks, payload MB/s (1 MB = 1e6 bytes)\n");
  for (const Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    run(dir, "state", 200, false, 300'000, c);
  }
  for (const Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    run(dir, "chart", 14'000, true, 6'000, c);
  }
  return 0;
}
