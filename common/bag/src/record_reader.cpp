#include "record_reader.hpp"

#include <algorithm>

namespace usv::bag::detail {

std::string hex(unsigned v) {
  static const char* digits = "0123456789abcdef";
  std::string s = "0x";
  s += digits[(v >> 4) & 0xF];
  s += digits[v & 0xF];
  return s;
}

RecordReader::RecordReader(McapInput& input, std::uint64_t begin, std::uint64_t end,
                           RecordSpan span)
    : input_(input), pos_(begin), end_(end), span_(std::move(span)) {}

const Record* RecordReader::next() {
  if (problem_ || pos_ >= end_) return nullptr;
  const std::uint64_t left = end_ - pos_;
  if (left < kRecordHeaderSize) {
    problem_ = FramingProblem{pos_, true, 0, 0, left};
    return nullptr;
  }
  const std::uint8_t* h = input_.read(pos_, kRecordHeaderSize, header_buffer_);
  const std::uint8_t opcode = h[0];
  const std::uint64_t length = load_le(&h[1], 8);
  if (length > left - kRecordHeaderSize) {
    problem_ = FramingProblem{pos_, false, opcode, length, left - kRecordHeaderSize};
    return nullptr;
  }
  std::copy(h, h + kRecordHeaderSize, record_.header);
  record_.opcode = opcode;
  record_.offset = pos_;
  record_.length = length;
  record_.content =
      input_.read(pos_ + kRecordHeaderSize, static_cast<std::size_t>(length), content_buffer_);
  pos_ += kRecordHeaderSize + length;
  return &record_;
}

std::string RecordReader::where(std::uint64_t offset) const {
  return span_.file_coordinates ? "byte " + std::to_string(span_.file_offset + offset)
                                : "uncompressed offset " + std::to_string(offset);
}

McapError RecordReader::framing_error() const {
  const FramingProblem& p = *problem_;
  const std::uint64_t at = span_.file_coordinates ? span_.file_offset + p.offset : span_.file_offset;
  if (p.header_cut) {
    return McapError(McapError::Kind::kLengthPastEnd, input_.name(), at,
                     span_.what + ": record at " + where(p.offset) +
                         " needs 9 bytes of opcode and length, only " +
                         std::to_string(p.available) + " left");
  }
  return McapError(McapError::Kind::kLengthPastEnd, input_.name(), at,
                   span_.what + ": record (opcode " + hex(p.opcode) + ") at " + where(p.offset) +
                       " claims " + std::to_string(p.length) + " bytes, only " +
                       std::to_string(p.available) + " left");
}

std::uint64_t RecordReader::error_offset() const {
  return span_.file_coordinates ? span_.file_offset + record_.offset : span_.file_offset;
}

ByteCursor RecordReader::cursor(const char* record_name) const {
  const std::uint64_t at = span_.file_coordinates
                               ? span_.file_offset + record_.offset + kRecordHeaderSize
                               : span_.file_offset;
  return ByteCursor(record_.content, static_cast<std::size_t>(record_.length), input_.name(), at,
                    record_name);
}

const std::uint8_t* SpanInput::read(std::uint64_t offset, std::size_t size,
                                    std::vector<std::uint8_t>&) {
  if (offset > size_ || size > size_ - offset) {
    throw McapError(McapError::Kind::kIo, name_, offset, "read past the end of an in-memory span");
  }
  return data_ + offset;
}

}  // namespace usv::bag::detail
