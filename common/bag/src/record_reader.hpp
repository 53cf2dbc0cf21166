#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "byte_io.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_io.hpp"

// The one framing loop of the reader: opcode, length, content, for every run of records in a
// file (data section, summary, the record at an index offset) and inside decompressed chunks.
namespace usv::bag::detail {

// Where a run of records lives, for cursors and error messages.
struct RecordSpan {
  std::string what;  // "data section", "summary", "chunk at byte 123", ...
  // With file coordinates, offset p in the run is file offset `file_offset + p` (the summary is
  // read into memory and starts at its file offset). Otherwise (a decompressed chunk) cursors
  // and errors name `file_offset`, the chunk's records field, and messages add the offset in the
  // uncompressed records.
  bool file_coordinates = true;
  std::uint64_t file_offset = 0;
};

struct Record {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // of the opcode, in the run's coordinates
  std::uint8_t header[kRecordHeaderSize] = {};
  const std::uint8_t* content = nullptr;  // valid until the next call to next()
  std::uint64_t length = 0;
};

// A record that does not fit in what is left of the run.
struct FramingProblem {
  std::uint64_t offset = 0;   // where the record starts
  bool header_cut = false;    // fewer than the 9 bytes of opcode and length are left
  std::uint8_t opcode = 0;    // read when !header_cut
  std::uint64_t length = 0;   // claimed, when !header_cut
  std::uint64_t available = 0;  // bytes left after the header (or in all, when header_cut)
};

std::string hex(unsigned v);

class RecordReader {
 public:
  // Reads records from `input` between `begin` and `end` (exclusive).
  RecordReader(McapInput& input, std::uint64_t begin, std::uint64_t end, RecordSpan span);

  // The next complete record; nullptr at the end of the run, or at a record that does not fit
  // (problem() says which).
  const Record* next();
  const std::optional<FramingProblem>& problem() const { return problem_; }
  // McapError (kLengthPastEnd) for problem(): names the run, the offset, and what did not fit.
  McapError framing_error() const;
  // Reads the current record's content; `record_name` names it in field errors.
  ByteCursor cursor(const char* record_name) const;
  // File offset that errors about the current record should name.
  std::uint64_t error_offset() const;
  // Where the next record starts.
  std::uint64_t position() const { return pos_; }
  const RecordSpan& span() const { return span_; }

 private:
  std::string where(std::uint64_t offset) const;

  McapInput& input_;
  std::uint64_t pos_;
  std::uint64_t end_;
  RecordSpan span_;
  Record record_;
  std::optional<FramingProblem> problem_;
  std::vector<std::uint8_t> header_buffer_;
  std::vector<std::uint8_t> content_buffer_;
};

// A McapInput over bytes owned elsewhere (the summary, a decompressed chunk).
class SpanInput : public McapInput {
 public:
  SpanInput(const std::uint8_t* data, std::size_t size, const std::string& name)
      : data_(data), size_(size), name_(name) {}
  std::uint64_t size() const override { return size_; }
  const std::uint8_t* read(std::uint64_t offset, std::size_t size,
                           std::vector<std::uint8_t>& buffer) override;
  const std::string& name() const override { return name_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  const std::string& name_;
};

}  // namespace usv::bag::detail
