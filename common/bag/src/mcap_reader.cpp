#include "usv/bag/mcap_reader.hpp"

#include <algorithm>
#include <cstring>
#include <queue>

#include "crc32.hpp"
#include "record_reader.hpp"
#include "records.hpp"
#include "usv/bag/mcap_error.hpp"

namespace usv::bag {

using detail::ByteCursor;
using detail::hex;
using detail::kRecordHeaderSize;
using detail::Record;
using detail::RecordReader;
using detail::RecordSpan;
using Kind = McapError::Kind;

struct McapReader::Slot {
  bool is_chunk = true;  // otherwise a Message record outside any chunk
  std::uint64_t offset = 0;
  std::uint64_t length = 0;  // whole record
  Timestamp start = 0;
  Timestamp end = 0;
  std::set<std::uint16_t> channels;  // empty: not known
};

namespace {

std::vector<std::uint8_t> read_vector(McapInput& input, std::uint64_t offset, std::size_t size) {
  std::vector<std::uint8_t> buffer;
  const std::uint8_t* p = input.read(offset, size, buffer);
  if (p != buffer.data()) buffer.assign(p, p + size);
  return buffer;
}

// The first record starts right after the magic, at byte 8.
McapError not_a_header(const std::string& path, std::uint8_t opcode) {
  return McapError(Kind::kUnexpectedOpcode, path, 8,
                   "first record has opcode " + hex(opcode) + ", expected Header (0x01)");
}

}  // namespace

McapReader::McapReader(const std::string& path, ReaderOptions options)
    : McapReader(std::make_unique<FileInput>(path), options) {}

McapReader::McapReader(std::unique_ptr<McapInput> input, ReaderOptions options)
    : path_(input->name()), options_(options), input_(std::move(input)) {
  open();
}

McapReader::~McapReader() = default;

void McapReader::open() {
  const std::uint64_t size = input_->size();
  report_.file_size = size;

  std::uint8_t head[8] = {};
  const std::size_t head_n = static_cast<std::size_t>(std::min<std::uint64_t>(size, 8));
  if (head_n > 0) std::memcpy(head, read_vector(*input_, 0, head_n).data(), head_n);
  if (std::memcmp(head, detail::kMagic, head_n) != 0) {
    throw McapError(Kind::kBadMagic, path_, 0, "not an MCAP file (wrong leading magic)");
  }
  if (size < 8 + kRecordHeaderSize) {
    throw McapError(Kind::kTooShort, path_, size,
                    "file holds " + std::to_string(size) + " bytes, too short for a Header");
  }

  const std::uint64_t tail_size = detail::kFooterRecordSize + 8;
  if (size >= 8 + tail_size) {
    const std::uint64_t footer_offset = size - tail_size;
    const std::vector<std::uint8_t> tail = read_vector(*input_, footer_offset, tail_size);
    const bool magic_ok = std::memcmp(&tail[detail::kFooterRecordSize], detail::kMagic, 8) == 0;
    const bool footer_ok = tail[0] == static_cast<std::uint8_t>(Opcode::kFooter) &&
                           detail::load_le(&tail[1], 8) == 20;
    if (magic_ok && footer_ok) {
      report_.complete = true;
      ByteCursor c(&tail[kRecordHeaderSize], 20, path_, footer_offset + kRecordHeaderSize,
                   "Footer");
      const detail::Footer footer = detail::parse_footer(c);
      if (footer.summary_start != 0 && !options_.force_linear_scan) {
        if (footer.summary_start < 8 + kRecordHeaderSize || footer.summary_start > footer_offset) {
          throw McapError(Kind::kLengthPastEnd, path_, footer_offset + 9,
                          "footer summary_start " + std::to_string(footer.summary_start) +
                              " lies outside the file's summary area");
        }
        const std::vector<std::uint8_t> summary = read_vector(
            *input_, footer.summary_start, footer_offset - footer.summary_start);
        if (footer.summary_crc != 0) {
          // The summary CRC runs from the summary's start through the footer's offset fields.
          std::uint32_t state =
              detail::crc32_update(detail::kCrc32Init, summary.data(), summary.size());
          state = detail::crc32_update(state, tail.data(), 1 + 8 + 8 + 8);
          const std::uint32_t actual = detail::crc32_final(state);
          if (actual != footer.summary_crc) {
            throw McapError(Kind::kBadCrc, path_, footer.summary_start,
                            "summary CRC mismatch: stored " + std::to_string(footer.summary_crc) +
                                ", computed " + std::to_string(actual));
          }
        }
        open_with_summary(footer_offset, footer.summary_start, summary);
        return;
      }
    }
  }
  scan_linear();
}

void McapReader::read_header_record() {
  RecordReader file(*input_, 8, report_.file_size, RecordSpan{"file", true, 0});
  const Record* r = file.next();
  // The opcode is checked before the length: a file that does not start with a Header is not
  // ours, whatever its first record claims.
  const std::uint8_t opcode = r != nullptr ? r->opcode : file.problem()->opcode;
  if (opcode != static_cast<std::uint8_t>(Opcode::kHeader)) throw not_a_header(path_, opcode);
  if (r == nullptr) throw file.framing_error();
  ByteCursor c = file.cursor("Header");
  const detail::Header header = detail::parse_header(c);
  profile_ = header.profile;
  library_ = header.library;
}

bool McapReader::register_definition(std::uint8_t opcode, ByteCursor& content) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kSchema: {
      Schema schema = detail::parse_schema(content);
      // Id 0 means "no schema" and cannot be defined.
      if (schema.id != 0) schemas_.emplace(schema.id, std::move(schema));
      return true;
    }
    case Opcode::kChannel: {
      Channel channel = detail::parse_channel(content);
      channels_.emplace(channel.id, std::move(channel));
      return true;
    }
    default:
      return false;
  }
}

void McapReader::open_with_summary(std::uint64_t footer_offset, std::uint64_t summary_start,
                                   const std::vector<std::uint8_t>& s) {
  report_.summary_present = true;
  read_header_record();

  detail::SpanInput summary_input(s.data(), s.size(), path_);
  RecordReader records(summary_input, 0, s.size(), RecordSpan{"summary", true, summary_start});
  while (const Record* r = records.next()) {
    ByteCursor c = records.cursor(detail::record_name(r->opcode));
    if (register_definition(r->opcode, c)) continue;
    switch (static_cast<Opcode>(r->opcode)) {
      case Opcode::kChunkIndex:
        chunk_indexes_.push_back(detail::parse_chunk_index(c));
        break;
      case Opcode::kStatistics:
        statistics_ = detail::parse_statistics(c);
        break;
      case Opcode::kMetadataIndex:
        metadata_indexes_.push_back(detail::parse_metadata_index(c));
        break;
      case Opcode::kAttachmentIndex:
        attachment_indexes_.push_back(detail::parse_attachment_index(c));
        break;
      default:
        break;  // SummaryOffset, and opcodes from newer writers: skipped as the spec asks
    }
  }
  if (records.problem()) throw records.framing_error();

  // Messages written outside chunks are not indexed; only a linear scan finds them.
  if (chunk_indexes_.empty() && statistics_ && statistics_->message_count > 0) {
    chunk_indexes_.clear();
    metadata_indexes_.clear();
    attachment_indexes_.clear();
    report_.summary_present = false;
    scan_linear();
    return;
  }

  for (const ChunkIndex& ci : chunk_indexes_) {
    if (ci.chunk_start_offset < 8 || ci.chunk_length < kRecordHeaderSize ||
        ci.chunk_start_offset > footer_offset ||
        ci.chunk_length > footer_offset - ci.chunk_start_offset) {
      throw McapError(Kind::kLengthPastEnd, path_, ci.chunk_start_offset,
                      "chunk index points at " + std::to_string(ci.chunk_length) +
                          " bytes past the data section");
    }
    auto slot = std::make_unique<Slot>();
    slot->offset = ci.chunk_start_offset;
    slot->length = ci.chunk_length;
    slot->start = ci.message_start_time;
    slot->end = ci.message_end_time;
    for (const auto& [id, offset] : ci.message_index_offsets) slot->channels.insert(id);
    slots_.push_back(std::move(slot));
  }
  std::sort(slots_.begin(), slots_.end(),
            [](const auto& a, const auto& b) { return a->offset < b->offset; });
  if (options_.verify_data_crc) verify_data_section_crc(summary_start);
}

void McapReader::verify_data_section_crc(std::uint64_t summary_start) {
  constexpr std::uint64_t kDataEndSize = kRecordHeaderSize + 4;
  if (summary_start < 8 + kDataEndSize) return;
  const std::uint64_t data_end = summary_start - kDataEndSize;
  RecordReader record(*input_, data_end, summary_start, RecordSpan{"DataEnd", true, 0});
  const Record* r = record.next();
  // A DataEnd extended by a newer writer is not where we look; its CRC then goes unchecked.
  if (r == nullptr || r->opcode != static_cast<std::uint8_t>(Opcode::kDataEnd) || r->length != 4) {
    return;
  }
  ByteCursor c = record.cursor("DataEnd");
  const std::uint32_t stored = detail::parse_data_end(c).data_section_crc;
  if (stored == 0) return;
  std::vector<std::uint8_t> block;
  std::uint32_t state = detail::kCrc32Init;
  for (std::uint64_t at = 0; at < data_end;) {
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(std::uint64_t{1} << 20, data_end - at));
    state = detail::crc32_update(state, input_->read(at, n, block), n);
    at += n;
  }
  const std::uint32_t actual = detail::crc32_final(state);
  if (actual != stored) {
    throw McapError(Kind::kBadCrc, path_, data_end,
                    "data section CRC mismatch: stored " + std::to_string(stored) + ", computed " +
                        std::to_string(actual));
  }
  report_.data_crc_checked = 1;
}

void McapReader::scan_linear() {
  const std::uint64_t size = report_.file_size;
  std::uint32_t crc_state = detail::crc32_update(detail::kCrc32Init, detail::kMagic, 8);
  bool seen_header = false;
  Statistics stats;
  auto count_message = [&](const detail::MessageRecord& m) {
    if (stats.message_count == 0 || m.log_time < stats.message_start_time) {
      stats.message_start_time = m.log_time;
    }
    stats.message_end_time = std::max(stats.message_end_time, m.log_time);
    ++stats.message_count;
    ++stats.channel_message_counts[m.channel_id];
  };
  auto stop_truncated = [&](std::uint64_t pos, std::string reason) {
    report_.unreadable_bytes = size - pos;
    report_.stop_reason = std::move(reason);
  };

  RecordReader file(*input_, 8, size, RecordSpan{"data section", true, 0});
  while (true) {
    const Record* r = file.next();
    if (r == nullptr && !file.problem()) {
      report_.stop_reason = "file ends after its last complete record, without a footer";
      break;
    }
    // A file extended by a crash but never written holds zeros; opcode 0 is not defined.
    const std::uint8_t opcode = r != nullptr ? r->opcode : file.problem()->opcode;
    const std::uint64_t pos = r != nullptr ? r->offset : file.problem()->offset;
    if (r == nullptr && file.problem()->header_cut) {
      stop_truncated(pos, "record header at byte " + std::to_string(pos) + " is cut off");
      break;
    }
    if (opcode == 0 && !report_.complete) {
      stop_truncated(pos, "zero-filled tail from byte " + std::to_string(pos));
      break;
    }
    if (r == nullptr) {
      // A complete file has no business ending in the middle of a record.
      if (report_.complete) throw file.framing_error();
      const detail::FramingProblem& p = *file.problem();
      stop_truncated(pos, "record (opcode " + hex(opcode) + ") at byte " + std::to_string(pos) +
                              " needs " + std::to_string(p.length) + " bytes, only " +
                              std::to_string(p.available) + " remain");
      break;
    }
    if (!seen_header && opcode != static_cast<std::uint8_t>(Opcode::kHeader)) {
      throw not_a_header(path_, opcode);
    }
    ByteCursor c = file.cursor(detail::record_name(opcode));
    const std::uint64_t record_length = kRecordHeaderSize + r->length;
    bool stop = false;
    if (!register_definition(opcode, c)) {
      switch (static_cast<Opcode>(opcode)) {
        case Opcode::kHeader:
          if (!seen_header) {
            const detail::Header header = detail::parse_header(c);
            profile_ = header.profile;
            library_ = header.library;
            seen_header = true;
          }
          break;
        case Opcode::kMessage: {
          const detail::MessageRecord m = detail::parse_message(c);
          auto slot = std::make_unique<Slot>();
          slot->is_chunk = false;
          slot->offset = pos;
          slot->length = record_length;
          slot->start = slot->end = m.log_time;
          slot->channels.insert(m.channel_id);
          slots_.push_back(std::move(slot));
          count_message(m);
          break;
        }
        case Opcode::kChunk: {
          auto slot = std::make_unique<Slot>();
          const detail::ChunkRecord chunk =
              read_chunk(c, pos, [&](const detail::MessageRecord& m, std::uint64_t) {
                slot->channels.insert(m.channel_id);
                count_message(m);
              });
          slot->offset = pos;
          slot->length = record_length;
          slot->start = chunk.message_start_time;
          slot->end = chunk.message_end_time;
          ChunkIndex ci;
          ci.message_start_time = chunk.message_start_time;
          ci.message_end_time = chunk.message_end_time;
          ci.chunk_start_offset = pos;
          ci.chunk_length = record_length;
          ci.compression = chunk.compression;
          ci.compressed_size = chunk.records_size;
          ci.uncompressed_size = chunk.uncompressed_size;
          chunk_indexes_.push_back(std::move(ci));
          ++stats.chunk_count;
          slots_.push_back(std::move(slot));
          break;
        }
        case Opcode::kMetadata: {
          const Metadata m = detail::parse_metadata(c);
          metadata_indexes_.push_back({pos, record_length, m.name});
          ++stats.metadata_count;
          break;
        }
        case Opcode::kAttachment: {
          // The CRC is checked when read_attachments() reads the attachment.
          const Attachment a = detail::parse_attachment(c, detail::CheckCrc::kNo);
          AttachmentIndex ai;
          ai.offset = pos;
          ai.length = record_length;
          ai.log_time = a.log_time;
          ai.create_time = a.create_time;
          ai.name = a.name;
          ai.media_type = a.media_type;
          ai.data_size = a.data.size();
          attachment_indexes_.push_back(std::move(ai));
          ++stats.attachment_count;
          break;
        }
        case Opcode::kDataEnd: {
          const std::uint32_t stored = detail::parse_data_end(c).data_section_crc;
          const std::uint32_t actual = detail::crc32_final(crc_state);
          if (stored != 0) {
            if (stored != actual) {
              throw McapError(Kind::kBadCrc, path_, pos,
                              "data section CRC mismatch: stored " + std::to_string(stored) +
                                  ", computed " + std::to_string(actual));
            }
            report_.data_crc_checked = 1;
          }
          stop = true;
          break;
        }
        case Opcode::kFooter:
          stop = true;
          break;
        default:
          break;  // MessageIndex (not needed when scanning) and unknown opcodes are skipped
      }
    }
    if (stop) break;
    crc_state = detail::crc32_update(crc_state, r->header, kRecordHeaderSize);
    crc_state = detail::crc32_update(crc_state, r->content, r->length);
  }
  if (!seen_header) {
    throw McapError(Kind::kTooShort, path_, 8, "file ends before its Header record is complete");
  }
  stats.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats.channel_count = static_cast<std::uint32_t>(channels_.size());
  statistics_ = stats;
}

RecordReader McapReader::record_at(std::uint64_t offset, std::uint64_t length, Opcode expected,
                                   const char* index) {
  const std::string name = detail::record_name(static_cast<std::uint8_t>(expected));
  if (length < kRecordHeaderSize || offset > report_.file_size ||
      length > report_.file_size - offset) {
    throw McapError(Kind::kLengthPastEnd, path_, offset,
                    std::string(index) + " points at " + std::to_string(length) + " bytes of a " +
                        name + " record past the end of the file (" +
                        std::to_string(report_.file_size) + " bytes)");
  }
  RecordReader reader(*input_, offset, offset + length,
                      RecordSpan{name + " at byte " + std::to_string(offset), true, 0});
  const Record* r = reader.next();
  const std::uint8_t opcode = r != nullptr ? r->opcode : reader.problem()->opcode;
  const std::uint64_t claimed = r != nullptr ? r->length : reader.problem()->length;
  if (opcode != static_cast<std::uint8_t>(expected)) {
    throw McapError(Kind::kUnexpectedOpcode, path_, offset,
                    std::string(index) + " points at opcode " + hex(opcode) + ", expected " +
                        name + " (" + hex(static_cast<unsigned>(expected)) + ")");
  }
  if (claimed != length - kRecordHeaderSize) {
    throw McapError(Kind::kLengthPastEnd, path_, offset,
                    name + " record claims " + std::to_string(claimed) + " bytes, its " + index +
                        " says " + std::to_string(length - kRecordHeaderSize));
  }
  return reader;
}

std::vector<Message> McapReader::load_slot(const Slot& slot) {
  std::vector<Message> out;
  auto take = [&](const detail::MessageRecord& m, std::uint64_t error_offset) {
    if (channels_.count(m.channel_id) == 0) {
      throw McapError(Kind::kUnknownChannel, path_, error_offset,
                      "message names channel " + std::to_string(m.channel_id) +
                          ", defined nowhere in the file");
    }
    out.push_back(detail::to_message(m));
  };
  if (!slot.is_chunk) {
    RecordReader record = record_at(slot.offset, slot.length, Opcode::kMessage, "message slot");
    ByteCursor c = record.cursor("Message");
    take(detail::parse_message(c), slot.offset);
    return out;
  }
  RecordReader record = record_at(slot.offset, slot.length, Opcode::kChunk, "chunk index");
  ByteCursor c = record.cursor("Chunk");
  read_chunk(c, slot.offset, take);
  return out;
}

detail::ChunkRecord McapReader::read_chunk(
    ByteCursor& content, std::uint64_t offset,
    const std::function<void(const detail::MessageRecord&, std::uint64_t)>& on_message) {
  const detail::ChunkRecord chunk = detail::parse_chunk(content);
  const std::vector<std::uint8_t> records =
      detail::decompress_records(chunk, options_.max_chunk_uncompressed_size, path_, offset);
  detail::SpanInput records_input(records.data(), records.size(), path_);
  RecordReader inner(records_input, 0, records.size(),
                     RecordSpan{"chunk at byte " + std::to_string(offset), false,
                                chunk.records_file_offset});
  while (const Record* r = inner.next()) {
    ByteCursor c = inner.cursor(detail::record_name(r->opcode));
    if (register_definition(r->opcode, c)) continue;
    if (r->opcode == static_cast<std::uint8_t>(Opcode::kMessage)) {
      on_message(detail::parse_message(c), inner.error_offset());
    }
  }
  if (inner.problem()) throw inner.framing_error();
  return chunk;
}

// What a MessageView needs between messages: the slots still to read and, by order, the
// messages of the slot being read (file order) or a heap merging the loaded slots (log time).
struct MessageView::State {
  struct Entry {
    Timestamp time;
    std::uint64_t slot_offset;
    std::size_t index;
    Message message;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.time != b.time) return a.time > b.time;
      if (a.slot_offset != b.slot_offset) return a.slot_offset > b.slot_offset;
      return a.index > b.index;
    }
  };

  MessageFilter filter;
  ReadOrder order = ReadOrder::kLogTime;
  std::set<std::uint16_t> wanted;  // empty: every channel
  std::vector<const McapReader::Slot*> candidates;
  std::size_t next_candidate = 0;
  bool started = false;
  bool done = false;
  std::vector<Message> batch;  // kFile: the messages of the slot being read
  std::size_t batch_next = 0;
  std::priority_queue<Entry, std::vector<Entry>, Later> heap;  // kLogTime
  Message current;

  bool passes(const Message& m) const {
    if (m.log_time < filter.start_time || m.log_time > filter.end_time) return false;
    return wanted.empty() || wanted.count(m.channel_id) != 0;
  }
};

MessageView McapReader::messages(const MessageFilter& filter, ReadOrder order) {
  auto state = std::make_unique<MessageView::State>();
  state->filter = filter;
  state->order = order;
  if (!filter.topics.empty()) {
    for (const auto& [id, channel] : channels_) {
      if (filter.topics.count(channel.topic) != 0) state->wanted.insert(id);
    }
    if (state->wanted.empty()) state->done = true;
  }
  for (const auto& slot : slots_) {
    if (state->done) break;
    if (slot->end < filter.start_time || slot->start > filter.end_time) continue;
    if (!state->wanted.empty() && !slot->channels.empty()) {
      const bool overlap =
          std::any_of(slot->channels.begin(), slot->channels.end(),
                      [&](std::uint16_t id) { return state->wanted.count(id) != 0; });
      if (!overlap) continue;
    }
    state->candidates.push_back(slot.get());
  }
  if (order == ReadOrder::kLogTime) {
    // Merge by log time, loading a chunk only once no loaded message can precede its start:
    // memory stays at the chunks whose time ranges overlap.
    std::stable_sort(state->candidates.begin(), state->candidates.end(),
                     [](const Slot* a, const Slot* b) {
                       return a->start != b->start ? a->start < b->start : a->offset < b->offset;
                     });
  }
  return MessageView(*this, std::move(state));
}

bool McapReader::advance(MessageView::State& s) {
  if (s.done) return false;
  if (s.order == ReadOrder::kFile) {
    while (true) {
      while (s.batch_next < s.batch.size()) {
        Message& m = s.batch[s.batch_next++];
        if (s.passes(m)) {
          s.current = std::move(m);
          return true;
        }
      }
      if (s.next_candidate == s.candidates.size()) break;
      s.batch = load_slot(*s.candidates[s.next_candidate++]);
      s.batch_next = 0;
    }
  } else {
    while (s.next_candidate < s.candidates.size() &&
           (s.heap.empty() || s.candidates[s.next_candidate]->start <= s.heap.top().time)) {
      const Slot* slot = s.candidates[s.next_candidate++];
      std::vector<Message> loaded = load_slot(*slot);
      for (std::size_t i = 0; i < loaded.size(); ++i) {
        if (!s.passes(loaded[i])) continue;
        const Timestamp t = loaded[i].log_time;
        s.heap.push(MessageView::State::Entry{t, slot->offset, i, std::move(loaded[i])});
      }
    }
    if (!s.heap.empty()) {
      // priority_queue::top is const; the entry is popped right after, so moving out is safe.
      s.current = std::move(const_cast<MessageView::State::Entry&>(s.heap.top()).message);
      s.heap.pop();
      return true;
    }
  }
  s.done = true;
  return false;
}

MessageView::MessageView(McapReader& reader, std::unique_ptr<State> state)
    : reader_(&reader), state_(std::move(state)) {}
MessageView::MessageView(MessageView&&) noexcept = default;
MessageView& MessageView::operator=(MessageView&&) noexcept = default;
MessageView::~MessageView() = default;

MessageView::Iterator MessageView::begin() {
  if (!state_->started) {
    state_->started = true;
    reader_->advance(*state_);
  }
  return Iterator(state_->done ? nullptr : this);
}

ChannelMessage MessageView::Iterator::operator*() const {
  const Message& m = view_->state_->current;
  // The channel is known: load_slot rejects a message on an undefined one.
  return ChannelMessage{view_->reader_->channels_.at(m.channel_id), m};
}

MessageView::Iterator& MessageView::Iterator::operator++() {
  if (!view_->reader_->advance(*view_->state_)) view_ = nullptr;
  return *this;
}

void McapReader::for_each_message(
    const MessageFilter& filter, ReadOrder order,
    const std::function<void(const Channel&, const Message&)>& on_message) {
  for (const ChannelMessage& m : messages(filter, order)) on_message(m.channel, m.message);
}

std::vector<Message> McapReader::read_messages(const MessageFilter& filter, ReadOrder order) {
  std::vector<Message> out;
  for (const ChannelMessage& m : messages(filter, order)) out.push_back(m.message);
  return out;
}

std::vector<Metadata> McapReader::read_metadata() {
  std::vector<Metadata> out;
  for (const MetadataIndex& mi : metadata_indexes_) {
    RecordReader record = record_at(mi.offset, mi.length, Opcode::kMetadata, "metadata index");
    ByteCursor c = record.cursor("Metadata");
    out.push_back(detail::parse_metadata(c));
  }
  return out;
}

std::vector<Attachment> McapReader::read_attachments() {
  std::vector<Attachment> out;
  for (const AttachmentIndex& ai : attachment_indexes_) {
    RecordReader record =
        record_at(ai.offset, ai.length, Opcode::kAttachment, "attachment index");
    ByteCursor c = record.cursor("Attachment");
    out.push_back(detail::parse_attachment(c, detail::CheckCrc::kYes));
  }
  return out;
}

Timestamp earliest_log_time(std::vector<std::unique_ptr<McapReader>>& readers) {
  std::optional<Timestamp> first;
  for (auto& r : readers) {
    MessageView view = r->messages({}, ReadOrder::kLogTime);
    const MessageView::Iterator earliest = view.begin();
    if (earliest == view.end()) continue;
    const Timestamp t = (*earliest).message.log_time;
    if (!first || t < *first) first = t;
  }
  return first.value_or(0);
}

}  // namespace usv::bag
