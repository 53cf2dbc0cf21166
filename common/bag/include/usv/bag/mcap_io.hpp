#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

// Where MCAP bytes go and come from. The writer writes through an McapOutput, the reader reads
// through an McapInput; each has a file and an in-memory implementation, so tests can write and
// read a file without touching the disk.
namespace usv::bag {

// A byte sink with a running CRC-32 over what was written since the last reset_crc(): the
// writer uses it for the data-section CRC (DataEnd) and the summary CRC (Footer) without
// buffering either section.
class McapOutput {
 public:
  virtual ~McapOutput() = default;

  // Appends `size` bytes. Throws McapError (kIo) when the sink fails.
  void write(const std::uint8_t* data, std::size_t size);
  // Bytes written so far: the offset of the next byte.
  std::uint64_t size() const { return size_; }
  // The CRC-32 of the bytes written since construction or the last reset_crc(); 0 when the
  // output was made without one.
  std::uint32_t crc() const;
  void reset_crc();

  // Pushes written bytes to their destination; `sync` also asks the disk to keep them.
  virtual void flush(bool sync) { (void)sync; }
  // Flushes and releases the destination. Idempotent.
  virtual void close() {}
  // Names the destination in error messages.
  virtual const std::string& name() const = 0;

 protected:
  // Without a CRC for a buffer whose CRC is taken once over the whole (the chunk being filled:
  // one pass over a megabyte costs less than a CRC update per record).
  explicit McapOutput(bool with_crc = true) : with_crc_(with_crc) {}
  virtual void handle_write(const std::uint8_t* data, std::size_t size) = 0;
  void reset_size() { size_ = 0; }

 private:
  bool with_crc_;
  std::uint64_t size_ = 0;
  std::uint32_t crc_state_ = 0xFFFFFFFFu;
};

// Creates or truncates a file. Throws McapError (kIo) naming the path on every failure.
class FileOutput : public McapOutput {
 public:
  explicit FileOutput(const std::string& path);
  // Closes the file if close() was not called; errors are swallowed there.
  ~FileOutput() override;
  FileOutput(const FileOutput&) = delete;
  FileOutput& operator=(const FileOutput&) = delete;

  void flush(bool sync) override;
  void close() override;
  const std::string& name() const override { return path_; }

 private:
  void handle_write(const std::uint8_t* data, std::size_t size) override;

  std::string path_;
  std::FILE* file_ = nullptr;
};

// Keeps everything in memory; `bytes()` is the whole file written so far.
class MemoryOutput : public McapOutput {
 public:
  explicit MemoryOutput(std::string name = "memory", bool with_crc = true)
      : McapOutput(with_crc), name_(std::move(name)) {}

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  // Forgets the bytes, the size and the CRC, keeping the allocation (the writer's chunk buffer).
  void clear();
  const std::string& name() const override { return name_; }

 private:
  void handle_write(const std::uint8_t* data, std::size_t size) override;

  std::string name_;
  std::vector<std::uint8_t> bytes_;
};

// Random-access bytes of one MCAP file.
class McapInput {
 public:
  virtual ~McapInput() = default;

  virtual std::uint64_t size() const = 0;
  // Returns `size` bytes starting at `offset`, either pointing into the input itself or read
  // into `buffer`; valid until `buffer` changes. Throws McapError (kIo) when they cannot be read.
  virtual const std::uint8_t* read(std::uint64_t offset, std::size_t size,
                                   std::vector<std::uint8_t>& buffer) = 0;
  // Names the source in error messages.
  virtual const std::string& name() const = 0;
};

// Opens a file read-only. Throws McapError (kIo) naming the path.
class FileInput : public McapInput {
 public:
  explicit FileInput(const std::string& path);
  ~FileInput() override;
  FileInput(const FileInput&) = delete;
  FileInput& operator=(const FileInput&) = delete;

  std::uint64_t size() const override { return size_; }
  const std::uint8_t* read(std::uint64_t offset, std::size_t size,
                           std::vector<std::uint8_t>& buffer) override;
  const std::string& name() const override { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// Reads bytes held in memory (copied in, so the caller's buffer may go away).
class MemoryInput : public McapInput {
 public:
  explicit MemoryInput(std::vector<std::uint8_t> bytes, std::string name = "memory")
      : bytes_(std::move(bytes)), name_(std::move(name)) {}

  std::uint64_t size() const override { return bytes_.size(); }
  const std::uint8_t* read(std::uint64_t offset, std::size_t size,
                           std::vector<std::uint8_t>& buffer) override;
  const std::string& name() const override { return name_; }

 private:
  std::vector<std::uint8_t> bytes_;
  std::string name_;
};

}  // namespace usv::bag
