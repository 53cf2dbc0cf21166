#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_types.hpp"

// Little-endian field encoding for MCAP records, and a bounds-checked cursor for decoding them.
namespace usv::bag::detail {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kRecordHeaderSize = 9;  // opcode + uint64 length
inline constexpr std::size_t kFooterRecordSize = kRecordHeaderSize + 8 + 8 + 4;

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void bytes(const std::uint8_t* data, std::size_t size) {
    if (size > 0) out_.insert(out_.end(), data, data + size);
  }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }
  void string_map(const KeyValueMap& map) {
    const std::size_t at = begin_length32();
    for (const auto& [k, v] : map) {
      string(k);
      string(v);
    }
    end_length32(at);
  }
  // Map<uint16, uint64>, as in ChunkIndex and Statistics.
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& map) {
    const std::size_t at = begin_length32();
    for (const auto& [k, v] : map) {
      u16(k);
      u64(v);
    }
    end_length32(at);
  }
  // Opens a record: returns the position of its length field, patched by end_record().
  std::size_t begin_record(Opcode op) {
    u8(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at) { patch(at, out_.size() - at - 8, 8); }
  std::size_t begin_length32() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_length32(std::size_t at) { patch(at, out_.size() - at - 4, 4); }
  std::size_t size() const { return out_.size(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void patch(std::size_t at, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::vector<std::uint8_t>& out_;
};

inline void store_le(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline std::uint64_t load_le(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

// Reads fields from one record's content. Every read is checked against the content's end and
// fails with kLengthPastEnd naming the record and field, at the field's file offset.
class ByteCursor {
 public:
  ByteCursor(const std::uint8_t* data, std::size_t size, const std::string& file,
             std::uint64_t file_offset, const char* record)
      : data_(data), size_(size), file_(file), base_(file_offset), record_(record) {}

  std::uint8_t u8(const char* field) { return static_cast<std::uint8_t>(fixed(field, 1)); }
  std::uint16_t u16(const char* field) { return static_cast<std::uint16_t>(fixed(field, 2)); }
  std::uint32_t u32(const char* field) { return static_cast<std::uint32_t>(fixed(field, 4)); }
  std::uint64_t u64(const char* field) { return fixed(field, 8); }

  std::string string(const char* field) {
    const std::uint32_t n = u32(field);
    need(field, n);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  std::vector<std::uint8_t> bytes(const char* field, std::uint64_t n) {
    need(field, n);
    std::vector<std::uint8_t> v(data_ + pos_, data_ + pos_ + n);
    pos_ += n;
    return v;
  }
  const std::uint8_t* skip(const char* field, std::uint64_t n) {
    need(field, n);
    const std::uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  KeyValueMap string_map(const char* field) {
    const std::uint32_t n = u32(field);
    need(field, n);
    ByteCursor inner(data_ + pos_, n, file_, base_ + pos_, record_);
    pos_ += n;
    KeyValueMap map;
    while (inner.remaining() > 0) {
      std::string k = inner.string(field);
      map[k] = inner.string(field);
    }
    return map;
  }
  // Map<uint16, uint64>, as in ChunkIndex and Statistics.
  std::map<std::uint16_t, std::uint64_t> u16_u64_map(const char* field) {
    const std::uint32_t n = u32(field);
    need(field, n);
    ByteCursor inner(data_ + pos_, n, file_, base_ + pos_, record_);
    pos_ += n;
    std::map<std::uint16_t, std::uint64_t> map;
    while (inner.remaining() > 0) {
      const std::uint16_t k = inner.u16(field);
      map[k] = inner.u64(field);
    }
    return map;
  }

  std::uint64_t remaining() const { return size_ - pos_; }
  std::uint64_t position() const { return pos_; }
  std::uint64_t file_offset() const { return base_ + pos_; }
  // The content's first byte, and the file offset the cursor reports for it.
  const std::uint8_t* begin() const { return data_; }
  const std::string& file() const { return file_; }
  std::uint64_t base_offset() const { return base_; }

 private:
  void need(const char* field, std::uint64_t n) const {
    if (n > size_ - pos_) {
      throw McapError(McapError::Kind::kLengthPastEnd, file_, base_ + pos_,
                      std::string(record_) + " field '" + field + "' needs " + std::to_string(n) +
                          " bytes, record has " + std::to_string(size_ - pos_) + " left");
    }
  }
  std::uint64_t fixed(const char* field, int n) {
    need(field, static_cast<std::uint64_t>(n));
    const std::uint64_t v = load_le(data_ + pos_, n);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string& file_;
  std::uint64_t base_;
  const char* record_;
};

}  // namespace usv::bag::detail
