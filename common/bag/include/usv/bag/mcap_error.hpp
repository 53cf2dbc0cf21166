#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace usv::bag {

// Every problem the MCAP reader, writer and recovery report is one of these, so a caller can
// catch one type and still tell a corrupt file from a truncated one or a disk error.
class McapError : public std::runtime_error {
 public:
  enum class Kind {
    kIo,                  // open/read/write/seek failed
    kTooShort,            // file shorter than the leading magic and Header
    kBadMagic,            // leading magic is not 0x89 "MCAP0\r\n"
    kBadCrc,              // a non-zero stored CRC does not match the bytes
    kLengthPastEnd,       // a record, chunk or field claims bytes past its container's end
    kUnknownCompression,  // a chunk names a compression we cannot decode
    kUnexpectedOpcode,    // a record where the format requires another (e.g. ChunkIndex target)
    kDecompression,       // the decompressor rejected the data or produced the wrong size
    kUnknownChannel,      // a message names a channel defined nowhere in the file
    kMalformed,           // anything else structurally wrong (zero schema id, bad field value)
  };

  McapError(Kind kind, std::string file, std::uint64_t offset, std::string problem);

  Kind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  // Byte offset from the start of the file where the problem was found.
  std::uint64_t offset() const { return offset_; }
  const std::string& problem() const { return problem_; }

 private:
  Kind kind_;
  std::string file_;
  std::uint64_t offset_;
  std::string problem_;
};

const char* to_string(McapError::Kind kind);

}  // namespace usv::bag
