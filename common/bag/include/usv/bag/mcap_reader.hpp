#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "usv/bag/mcap_types.hpp"

namespace usv::bag {

struct ReaderOptions {
  // Check the DataEnd CRC over the whole data section when the file is opened through its
  // summary. This reads the whole file once; info() turns it off. A linear scan always checks.
  bool verify_data_crc = true;
  // Ignore the summary even when it is present and scan records from the start.
  bool force_linear_scan = false;
  // Chunks claiming more uncompressed bytes than this are rejected (kMalformed) before any
  // allocation, so a corrupt size field cannot exhaust memory.
  std::uint64_t max_chunk_uncompressed_size = std::uint64_t{1} << 30;
};

enum class ReadOrder {
  kLogTime,  // ascending log_time; ties keep file order
  kFile,     // the order records appear in the file
};

struct MessageFilter {
  std::set<std::string> topics;        // empty: every topic
  Timestamp start_time = 0;            // inclusive
  Timestamp end_time = ~Timestamp{0};  // inclusive
};

// How the file was opened and, for a file without a footer, how much of it was unusable.
struct ScanReport {
  bool summary_present = false;  // opened through Footer + summary (fast path)
  bool complete = false;         // trailing Footer and magic are present
  std::uint64_t file_size = 0;
  // Bytes after the last complete record (a truncated record, or a zero-filled tail); 0 for a
  // complete file. Completed chunks before that point are all readable.
  std::uint64_t unreadable_bytes = 0;
  std::string stop_reason;             // why the linear scan stopped early, empty otherwise
  std::uint64_t data_crc_checked = 0;  // 1 when a non-zero data-section CRC was verified
};

// Reads an MCAP file. With a summary (complete file) it seeks to the footer, reads the summary
// and uses the chunk indexes; without one (a recorder killed mid-file) it scans records from the
// start, keeps every complete chunk and stops cleanly at the first truncated record.
//
// Every failure is a McapError naming the file, the byte offset and the problem. Unknown
// opcodes are skipped, as the specification requires.
class McapReader {
 public:
  // Opens the file and reads its summary or scans it. Throws McapError.
  explicit McapReader(const std::string& path, ReaderOptions options = {});
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const { return path_; }
  const ScanReport& report() const { return report_; }
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  // From the summary, or rebuilt by the linear scan (without message index offsets).
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const std::optional<Statistics>& statistics() const { return statistics_; }
  const std::vector<MetadataIndex>& metadata_indexes() const { return metadata_indexes_; }
  const std::vector<AttachmentIndex>& attachment_indexes() const { return attachment_indexes_; }

  // Calls `on_message` for every message passing `filter`, in `order`. Throws McapError for a
  // corrupt chunk (bad CRC, failed decompression, record past the chunk's end) or a message on
  // a channel defined nowhere.
  void for_each_message(const MessageFilter& filter, ReadOrder order,
                        const std::function<void(const Channel&, const Message&)>& on_message);
  std::vector<Message> read_messages(const MessageFilter& filter = {},
                                     ReadOrder order = ReadOrder::kLogTime);

  std::vector<Metadata> read_metadata();
  std::vector<Attachment> read_attachments();

  // Opaque; public only so the implementation's helpers can name it.
  struct Slot;

 private:
  void open_with_summary(std::uint64_t footer_offset, std::uint64_t summary_start,
                         const std::vector<std::uint8_t>& summary);
  void read_header_record();
  void scan_linear();
  void verify_data_section_crc(std::uint64_t summary_start);
  std::vector<Message> load_slot(const Slot& slot);

  std::string path_;
  ReaderOptions options_;
  int fd_ = -1;
  ScanReport report_;
  std::string profile_;
  std::string library_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::optional<Statistics> statistics_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
  std::vector<std::unique_ptr<Slot>> slots_;  // chunks and loose messages, in file order
};

}  // namespace usv::bag
