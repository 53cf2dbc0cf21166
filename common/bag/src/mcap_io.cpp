#include "usv/bag/mcap_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "crc32.hpp"
#include "usv/bag/mcap_error.hpp"

namespace usv::bag {

using Kind = McapError::Kind;

void McapOutput::write(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  handle_write(data, size);
  if (with_crc_) crc_state_ = detail::crc32_update(crc_state_, data, size);
  size_ += size;
}

std::uint32_t McapOutput::crc() const { return with_crc_ ? detail::crc32_final(crc_state_) : 0; }

void McapOutput::reset_crc() { crc_state_ = detail::kCrc32Init; }

FileOutput::FileOutput(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw McapError(Kind::kIo, path, 0, std::string("cannot create file: ") + std::strerror(errno));
  }
}

FileOutput::~FileOutput() {
  if (file_ != nullptr) std::fclose(file_);
}

void FileOutput::handle_write(const std::uint8_t* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size) {
    throw McapError(Kind::kIo, path_, this->size(),
                    std::string("write failed: ") + std::strerror(errno));
  }
}

void FileOutput::flush(bool sync) {
  if (file_ == nullptr) return;
  if (std::fflush(file_) != 0) {
    throw McapError(Kind::kIo, path_, size(), std::string("flush failed: ") + std::strerror(errno));
  }
  if (sync) ::fsync(fileno(file_));
}

void FileOutput::close() {
  if (file_ == nullptr) return;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) {
    throw McapError(Kind::kIo, path_, size(), std::string("close failed: ") + std::strerror(errno));
  }
}

void MemoryOutput::handle_write(const std::uint8_t* data, std::size_t size) {
  bytes_.insert(bytes_.end(), data, data + size);
}

void MemoryOutput::clear() {
  bytes_.clear();
  reset_size();
  reset_crc();
}

FileInput::FileInput(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    throw McapError(Kind::kIo, path, 0, std::string("cannot open: ") + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int error = errno;
    ::close(fd_);
    throw McapError(Kind::kIo, path, 0, std::string("cannot stat: ") + std::strerror(error));
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

FileInput::~FileInput() {
  if (fd_ >= 0) ::close(fd_);
}

const std::uint8_t* FileInput::read(std::uint64_t offset, std::size_t size,
                                    std::vector<std::uint8_t>& buffer) {
  buffer.resize(size);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n =
        ::pread(fd_, buffer.data() + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw McapError(Kind::kIo, path_, offset + done,
                      std::string("read failed: ") + std::strerror(errno));
    }
    if (n == 0) throw McapError(Kind::kIo, path_, offset + done, "unexpected end of file");
    done += static_cast<std::size_t>(n);
  }
  return buffer.data();
}

const std::uint8_t* MemoryInput::read(std::uint64_t offset, std::size_t size,
                                      std::vector<std::uint8_t>&) {
  if (offset > bytes_.size() || size > bytes_.size() - offset) {
    throw McapError(Kind::kIo, name_, offset,
                    "unexpected end of input: " + std::to_string(size) + " bytes wanted, " +
                        std::to_string(offset > bytes_.size() ? 0 : bytes_.size() - offset) +
                        " left");
  }
  return bytes_.data() + offset;
}

}  // namespace usv::bag
