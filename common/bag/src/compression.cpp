#include "compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <memory>

#include "usv/bag/mcap_error.hpp"

namespace usv::bag::detail {
namespace {

void compress_zstd(int level, const std::uint8_t* data, std::size_t size,
                   std::vector<std::uint8_t>& out) {
  // One context per thread: creating one per chunk costs more than compressing a small chunk.
  thread_local std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> ctx(ZSTD_createCCtx(),
                                                                        &ZSTD_freeCCtx);
  const std::size_t start = out.size();
  out.resize(start + ZSTD_compressBound(size));
  const std::size_t n =
      ZSTD_compressCCtx(ctx.get(), out.data() + start, out.size() - start, data, size, level);
  if (ZSTD_isError(n)) {
    throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  }
  out.resize(start + n);
}

void compress_lz4(int level, const std::uint8_t* data, std::size_t size,
                  std::vector<std::uint8_t>& out) {
  LZ4F_preferences_t prefs{};
  prefs.compressionLevel = level;
  // The content size in the frame header lets readers allocate once.
  prefs.frameInfo.contentSize = size;
  const std::size_t start = out.size();
  out.resize(start + LZ4F_compressFrameBound(size, &prefs));
  const std::size_t n =
      LZ4F_compressFrame(out.data() + start, out.size() - start, data, size, &prefs);
  if (LZ4F_isError(n)) {
    throw std::runtime_error(std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
  }
  out.resize(start + n);
}

std::vector<std::uint8_t> decompress_zstd(const std::uint8_t* data, std::size_t size,
                                          std::uint64_t expected, const std::string& file,
                                          std::uint64_t offset) {
  thread_local std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(),
                                                                        &ZSTD_freeDCtx);
  // A frame that declares its size must declare the chunk's size: checking first avoids
  // decoding garbage into a buffer sized from a corrupt field.
  const unsigned long long declared = ZSTD_getFrameContentSize(data, size);
  if (declared == ZSTD_CONTENTSIZE_ERROR) {
    throw McapError(McapError::Kind::kDecompression, file, offset, "not a zstd frame");
  }
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != expected) {
    throw McapError(McapError::Kind::kDecompression, file, offset,
                    "zstd frame holds " + std::to_string(declared) + " bytes, chunk says " +
                        std::to_string(expected));
  }
  std::vector<std::uint8_t> out(expected);
  const std::size_t n = ZSTD_decompressDCtx(ctx.get(), out.data(), out.size(), data, size);
  if (ZSTD_isError(n)) {
    throw McapError(McapError::Kind::kDecompression, file, offset,
                    std::string("zstd: ") + ZSTD_getErrorName(n));
  }
  if (n != expected) {
    throw McapError(
        McapError::Kind::kDecompression, file, offset,
        "zstd produced " + std::to_string(n) + " bytes, chunk says " + std::to_string(expected));
  }
  return out;
}

std::vector<std::uint8_t> decompress_lz4(const std::uint8_t* data, std::size_t size,
                                         std::uint64_t expected, const std::string& file,
                                         std::uint64_t offset) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
    throw McapError(McapError::Kind::kDecompression, file, offset, "lz4: no context");
  }
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(
      raw, &LZ4F_freeDecompressionContext);
  // As for zstd: a frame that declares its content size must declare the chunk's, checked
  // before the output buffer is allocated.
  LZ4F_frameInfo_t frame{};
  std::size_t in_pos = size;
  std::size_t hint = LZ4F_getFrameInfo(ctx.get(), &frame, data, &in_pos);
  if (LZ4F_isError(hint)) {
    throw McapError(McapError::Kind::kDecompression, file, offset,
                    std::string("lz4: ") + LZ4F_getErrorName(hint));
  }
  if (frame.contentSize != 0 && frame.contentSize != expected) {
    throw McapError(McapError::Kind::kDecompression, file, offset,
                    "lz4 frame holds " + std::to_string(frame.contentSize) + " bytes, chunk says " +
                        std::to_string(expected));
  }
  std::vector<std::uint8_t> out(expected);
  std::size_t out_pos = 0;
  while (hint != 0) {
    std::size_t in_n = size - in_pos;
    std::size_t out_n = out.size() - out_pos;
    if (in_n == 0) {
      throw McapError(McapError::Kind::kDecompression, file, offset, "lz4 frame is truncated");
    }
    hint = LZ4F_decompress(ctx.get(), out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
    if (LZ4F_isError(hint)) {
      throw McapError(McapError::Kind::kDecompression, file, offset,
                      std::string("lz4: ") + LZ4F_getErrorName(hint));
    }
    in_pos += in_n;
    out_pos += out_n;
    if (in_n == 0 && out_n == 0 && hint != 0) {
      // No progress: the output is full but the frame wants to write more.
      throw McapError(
          McapError::Kind::kDecompression, file, offset,
          "lz4 frame holds more than the chunk's " + std::to_string(expected) + " bytes");
    }
  }
  if (out_pos != expected) {
    throw McapError(McapError::Kind::kDecompression, file, offset,
                    "lz4 produced " + std::to_string(out_pos) + " bytes, chunk says " +
                        std::to_string(expected));
  }
  return out;
}

}  // namespace

void compress(Compression compression, int level, const std::uint8_t* data, std::size_t size,
              std::vector<std::uint8_t>& out) {
  switch (compression) {
    case Compression::kZstd:
      compress_zstd(level == 0 ? 1 : level, data, size, out);
      return;
    case Compression::kLz4:
      compress_lz4(level, data, size, out);
      return;
    case Compression::kNone:
      out.insert(out.end(), data, data + size);
      return;
  }
}

std::vector<std::uint8_t> decompress(const std::string& compression, const std::uint8_t* data,
                                     std::size_t size, std::uint64_t uncompressed_size,
                                     const std::string& file, std::uint64_t offset) {
  if (compression.empty()) {
    if (size != uncompressed_size) {
      throw McapError(McapError::Kind::kMalformed, file, offset,
                      "uncompressed chunk holds " + std::to_string(size) + " bytes but declares " +
                          std::to_string(uncompressed_size));
    }
    return std::vector<std::uint8_t>(data, data + size);
  }
  if (compression == "zstd") return decompress_zstd(data, size, uncompressed_size, file, offset);
  if (compression == "lz4") return decompress_lz4(data, size, uncompressed_size, file, offset);
  throw McapError(McapError::Kind::kUnknownCompression, file, offset,
                  "unknown chunk compression '" + compression + "'");
}

}  // namespace usv::bag::detail
