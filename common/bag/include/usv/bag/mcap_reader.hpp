#pragma once

#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "usv/bag/mcap_io.hpp"
#include "usv/bag/mcap_types.hpp"

namespace usv::bag {

namespace detail {
class ByteCursor;
class RecordReader;
struct ChunkRecord;
struct MessageRecord;
}  // namespace detail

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

class McapReader;

// One message and the channel it was written on, as a MessageView yields them.
struct ChannelMessage {
  const Channel& channel;
  const Message& message;
};

// The messages of a reader that pass a filter, read lazily chunk by chunk, in one pass:
//   for (const auto& [channel, message] : reader.messages(filter)) { ... break; ... }
// Leaving the loop stops reading. The reader must outlive the view; a ChannelMessage is valid
// until the iterator moves on. Advancing throws McapError as for_each_message does.
class MessageView {
 public:
  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = ChannelMessage;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = ChannelMessage;

    ChannelMessage operator*() const;
    Iterator& operator++();
    bool operator==(const Iterator& other) const { return view_ == other.view_; }
    bool operator!=(const Iterator& other) const { return view_ != other.view_; }

   private:
    friend class MessageView;
    explicit Iterator(MessageView* view) : view_(view) {}
    MessageView* view_;  // nullptr: the end
  };

  MessageView(MessageView&&) noexcept;
  MessageView& operator=(MessageView&&) noexcept;
  ~MessageView();

  // Reads up to the first message on the first call; later calls continue where it stands.
  Iterator begin();
  Iterator end() { return Iterator(nullptr); }

  // Opaque; public only so the implementation's helpers can name it.
  struct State;

 private:
  friend class McapReader;
  MessageView(McapReader& reader, std::unique_ptr<State> state);

  McapReader* reader_;
  std::unique_ptr<State> state_;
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
  // Reads from any input, e.g. a MemoryInput holding what a MemoryOutput received.
  explicit McapReader(std::unique_ptr<McapInput> input, ReaderOptions options = {});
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

  // The messages passing `filter`, in `order`, as a view a loop can leave early. Throws
  // McapError while iterating for a corrupt chunk (bad CRC, failed decompression, record past
  // the chunk's end) or a message on a channel defined nowhere.
  MessageView messages(const MessageFilter& filter = {}, ReadOrder order = ReadOrder::kLogTime);
  // Calls `on_message` for every message of messages(filter, order).
  void for_each_message(const MessageFilter& filter, ReadOrder order,
                        const std::function<void(const Channel&, const Message&)>& on_message);
  std::vector<Message> read_messages(const MessageFilter& filter = {},
                                     ReadOrder order = ReadOrder::kLogTime);

  std::vector<Metadata> read_metadata();
  std::vector<Attachment> read_attachments();

  // Opaque; public only so the implementation's helpers can name it.
  struct Slot;

 private:
  friend class MessageView;

  void open();
  void open_with_summary(std::uint64_t footer_offset, std::uint64_t summary_start,
                         const std::vector<std::uint8_t>& summary);
  void read_header_record();
  void scan_linear();
  void verify_data_section_crc(std::uint64_t summary_start);
  // Adds a Schema or Channel record (the first definition of an id wins); false for any other.
  bool register_definition(std::uint8_t opcode, detail::ByteCursor& content);
  // The record an index entry points at, checked for bounds, opcode and length; the returned
  // reader's current record is it. `index` names the entry in errors ("metadata index").
  detail::RecordReader record_at(std::uint64_t offset, std::uint64_t length, Opcode expected,
                                 const char* index);
  std::vector<Message> load_slot(const Slot& slot);
  // Parses, decompresses and checks the Chunk record at file offset `offset`, registers the
  // schemas and channels in it and calls `on_message(message, offset for errors)` for each
  // message. Returns the chunk's fields; its `records` point into `content`.
  detail::ChunkRecord read_chunk(
      detail::ByteCursor& content, std::uint64_t offset,
      const std::function<void(const detail::MessageRecord&, std::uint64_t)>& on_message);
  // Moves `state` to its next message; false at the end.
  bool advance(MessageView::State& state);

  std::string path_;
  ReaderOptions options_;
  std::unique_ptr<McapInput> input_;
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

// The earliest log time of a recording's files, reading only the first message of each (0 when
// none has a message): where `play --start-offset` and `convert --start-offset` count from.
Timestamp earliest_log_time(std::vector<std::unique_ptr<McapReader>>& readers);

}  // namespace usv::bag
