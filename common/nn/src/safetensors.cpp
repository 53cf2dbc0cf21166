#include "usv/nn/safetensors.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace usv::nn {

namespace {

constexpr std::uint64_t kMaxHeaderBytes = 100'000'000;  // the reference implementation's cap
// The largest model file read (the shipped models are below 1 MB): the file is read whole.
constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{1} << 30;

bool host_is_little_endian() {
  const std::uint32_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

// Element count of shape, or -1 if it is negative or exceeds limit.
std::int64_t element_count(const std::vector<std::int64_t>& shape, std::uint64_t limit) {
  std::uint64_t count = 1;
  for (std::int64_t dim : shape) {
    if (dim < 0) return -1;
    if (dim != 0 && count > limit / static_cast<std::uint64_t>(dim)) return -1;
    count *= static_cast<std::uint64_t>(dim);
  }
  return static_cast<std::int64_t>(count);
}

void write_all(int fd, const char* data, std::size_t size, const std::string& tmp_path) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      throw ModelFileError(tmp_path, std::string("write failed: ") + std::strerror(errno));
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
}

struct Entry {
  std::string name;
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
};

}  // namespace

ModelFileError::ModelFileError(const std::string& path, const std::string& problem)
    : std::runtime_error("model file '" + path + "': " + problem), path_(path) {}

void save_safetensors(const std::string& path, const TensorMap& tensors, const Metadata& metadata) {
  if (!host_is_little_endian()) throw ModelFileError(path, "big-endian hosts are not supported");
  nlohmann::json header = nlohmann::json::object();
  nlohmann::json meta = nlohmann::json::object();
  for (const auto& [key, value] : metadata) meta[key] = value;
  const std::pair<const char*, const char*> fixed[] = {{"format", kModelFormat},
                                                       {"format_version", kModelFormatVersion}};
  for (const auto& [key, value] : fixed) {
    if (metadata.count(key) && metadata.at(key) != value) {
      throw ModelFileError(path, std::string("metadata key '") + key + "' is reserved (must be '" +
                                     value + "', got '" + metadata.at(key) + "')");
    }
    meta[key] = value;
  }
  header["__metadata__"] = meta;
  std::uint64_t offset = 0;
  for (const auto& [name, tensor] : tensors) {
    if (name.empty() || name == "__metadata__") {
      throw ModelFileError(path, "invalid tensor name '" + name + "'");
    }
    const std::int64_t count = element_count(tensor.shape, UINT64_MAX / 4);
    if (count < 0 || static_cast<std::uint64_t>(count) != tensor.values.size()) {
      throw ModelFileError(path, "tensor '" + name + "' has shape " + shape_text(tensor.shape) +
                                     " but " + std::to_string(tensor.values.size()) + " values");
    }
    const std::uint64_t bytes = static_cast<std::uint64_t>(count) * sizeof(float);
    header[name] = {
        {"dtype", "F32"}, {"shape", tensor.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string header_text = header.dump();
  // Pad with spaces so the data section starts 8-byte aligned, as the reference writer does.
  header_text.append((8 - header_text.size() % 8) % 8, ' ');
  const std::uint64_t header_size = header_text.size();
  char length_bytes[8];
  for (int i = 0; i < 8; ++i) length_bytes[i] = static_cast<char>((header_size >> (8 * i)) & 0xff);

  const std::string tmp_path = path + ".tmp";
  const int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw ModelFileError(tmp_path, std::string("cannot create: ") + std::strerror(errno));
  try {
    write_all(fd, length_bytes, sizeof(length_bytes), tmp_path);
    write_all(fd, header_text.data(), header_text.size(), tmp_path);
    for (const auto& [name, tensor] : tensors) {
      write_all(fd, reinterpret_cast<const char*>(tensor.values.data()),
                tensor.values.size() * sizeof(float), tmp_path);
    }
    // Durable before it becomes visible: the rename must not publish a file whose data
    // is still only in the page cache.
    if (::fsync(fd) != 0)
      throw ModelFileError(tmp_path, std::string("fsync failed: ") + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp_path.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    ::unlink(tmp_path.c_str());
    throw ModelFileError(tmp_path, std::string("close failed: ") + std::strerror(errno));
  }
  if (::rename(tmp_path.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp_path.c_str());
    throw ModelFileError(path, "cannot rename " + tmp_path + " into place: " + reason);
  }
}

SafetensorsFile load_safetensors(const std::string& path) {
  if (!host_is_little_endian()) throw ModelFileError(path, "big-endian hosts are not supported");
  // A path the file system refuses (a name over NAME_MAX, a folder without search permission)
  // is said so, not called missing.
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (ec) throw ModelFileError(path, "cannot be looked up: " + ec.message());
  if (!exists) throw ModelFileError(path, "file does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) throw ModelFileError(path, "not a regular file");
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  if (!ec && file_bytes > kMaxModelFileBytes) {
    throw ModelFileError(path, std::to_string(file_bytes) + " bytes, more than the limit of " +
                                   std::to_string(kMaxModelFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path, "cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();

  if (bytes.size() < 8) {
    throw ModelFileError(path, "truncated: " + std::to_string(bytes.size()) +
                                   " bytes, too short for the 8-byte header length");
  }
  std::uint64_t header_size = 0;
  for (int i = 7; i >= 0; --i) {
    header_size =
        (header_size << 8) | static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]);
  }
  const std::uint64_t after_length = bytes.size() - 8;
  if (header_size > kMaxHeaderBytes) {
    throw ModelFileError(path, "header length " + std::to_string(header_size) +
                                   " exceeds the limit of " + std::to_string(kMaxHeaderBytes));
  }
  if (header_size > after_length) {
    throw ModelFileError(path, "truncated: header length " + std::to_string(header_size) +
                                   " is larger than the " + std::to_string(after_length) +
                                   " bytes that follow it");
  }
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.begin() + 8,
                                   bytes.begin() + 8 + static_cast<std::ptrdiff_t>(header_size));
  } catch (const nlohmann::json::exception& error) {
    // Not only parse_error: a number beyond a double's range (1e999) is out_of_range (406).
    throw ModelFileError(path, std::string("header is not valid JSON: ") + error.what());
  }
  if (!header.is_object()) throw ModelFileError(path, "header is not a JSON object");

  SafetensorsFile file;
  file.path = path;
  if (!header.contains("__metadata__")) {
    throw ModelFileError(path, "header has no \"__metadata__\" (missing format keys)");
  }
  const nlohmann::json& meta = header.at("__metadata__");
  if (!meta.is_object()) throw ModelFileError(path, "\"__metadata__\" is not a JSON object");
  for (const auto& item : meta.items()) {
    if (!item.value().is_string()) {
      throw ModelFileError(
          path, "metadata value of '" + item.key() + "' is not a string: " + item.value().dump());
    }
    file.metadata[item.key()] = item.value().get<std::string>();
  }
  for (const char* key : {"format", "format_version"}) {
    if (!file.metadata.count(key)) {
      throw ModelFileError(path, std::string("metadata key '") + key + "' is missing");
    }
  }
  if (file.metadata.at("format") != kModelFormat) {
    throw ModelFileError(path, "metadata format is '" + file.metadata.at("format") +
                                   "', expected '" + kModelFormat + "'");
  }
  if (file.metadata.at("format_version") != kModelFormatVersion) {
    throw ModelFileError(path, "unsupported format_version '" + file.metadata.at("format_version") +
                                   "' (this build reads '" + kModelFormatVersion + "')");
  }

  const std::uint64_t data_size = after_length - header_size;
  std::vector<Entry> entries;
  for (const auto& item : header.items()) {
    const std::string& name = item.key();
    if (name == "__metadata__") continue;
    const nlohmann::json& info = item.value();
    const std::string where = "tensor '" + name + "'";
    if (!info.is_object() || !info.contains("dtype") || !info.contains("shape") ||
        !info.contains("data_offsets")) {
      throw ModelFileError(path, where + " needs \"dtype\", \"shape\" and \"data_offsets\"");
    }
    if (!info.at("dtype").is_string() || info.at("dtype").get<std::string>() != "F32") {
      throw ModelFileError(
          path, where + " has dtype " + info.at("dtype").dump() + "; only \"F32\" is supported");
    }
    const nlohmann::json& shape_json = info.at("shape");
    TensorData tensor;
    bool shape_ok = shape_json.is_array();
    for (const auto& dim : shape_json) {
      shape_ok = shape_ok && dim.is_number_unsigned();
      if (shape_ok) tensor.shape.push_back(dim.get<std::int64_t>());
    }
    if (!shape_ok) {
      throw ModelFileError(path, where + " has an invalid shape " + shape_json.dump());
    }
    const nlohmann::json& offsets = info.at("data_offsets");
    if (!offsets.is_array() || offsets.size() != 2 || !offsets[0].is_number_unsigned() ||
        !offsets[1].is_number_unsigned()) {
      throw ModelFileError(path, where + " has invalid data_offsets " + offsets.dump());
    }
    Entry entry{name, offsets[0].get<std::uint64_t>(), offsets[1].get<std::uint64_t>()};
    if (entry.begin > entry.end) {
      throw ModelFileError(path, where + " has data_offsets out of order " + offsets.dump());
    }
    if (entry.end > data_size) {
      throw ModelFileError(path, "truncated: " + where + " data_offsets end at " +
                                     std::to_string(entry.end) + ", past the " +
                                     std::to_string(data_size) + "-byte data section");
    }
    const std::int64_t count = element_count(tensor.shape, data_size / sizeof(float));
    if (count < 0 || static_cast<std::uint64_t>(count) * sizeof(float) != entry.end - entry.begin) {
      throw ModelFileError(path, where + " has shape " + shape_text(tensor.shape) +
                                     " but data_offsets " + offsets.dump() + " span " +
                                     std::to_string(entry.end - entry.begin) + " bytes");
    }
    tensor.values.resize(static_cast<std::size_t>(count));
    if (count > 0) {
      std::memcpy(tensor.values.data(), bytes.data() + 8 + header_size + entry.begin,
                  static_cast<std::size_t>(count) * sizeof(float));
    }
    file.tensors.emplace(name, std::move(tensor));
    entries.push_back(std::move(entry));
  }

  // The format requires the data section to be covered exactly: no overlap, no holes.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  std::uint64_t covered = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].begin < covered) {
      throw ModelFileError(path, "tensor '" + entries[i].name + "' data overlaps tensor '" +
                                     entries[i - 1].name + "'");
    }
    if (entries[i].begin > covered) {
      throw ModelFileError(path, "gap in the data section before tensor '" + entries[i].name +
                                     "' (bytes " + std::to_string(covered) + " to " +
                                     std::to_string(entries[i].begin) + " unused)");
    }
    covered = entries[i].end;
  }
  if (covered != data_size) {
    throw ModelFileError(
        path, std::to_string(data_size - covered) + " trailing bytes after the last tensor");
  }
  return file;
}

}  // namespace usv::nn
