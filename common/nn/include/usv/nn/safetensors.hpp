#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::nn {

// Every problem reading or writing a model file. The message names the file and what
// is wrong with it.
class ModelFileError : public std::runtime_error {
 public:
  ModelFileError(const std::string& path, const std::string& problem);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// What the file format calls itself; load_safetensors rejects files without them.
inline constexpr const char* kModelFormat = "usv-planning-model";
inline constexpr const char* kModelFormatVersion = "1";

struct TensorData {
  std::vector<std::int64_t> shape;  // row-major; a 0-d tensor has shape {} and one value
  std::vector<float> values;
};

using TensorMap = std::map<std::string, TensorData>;  // sorted by name, as written
using Metadata = std::map<std::string, std::string>;

struct SafetensorsFile {
  std::string path;
  TensorMap tensors;
  Metadata metadata;  // includes "format" and "format_version"
};

// Writes a safetensors file (README.md, "Model file"): F32 tensors in name order, data
// packed without gaps, metadata plus format / format_version. Writes "<path>.tmp"
// first and renames it over path, so a crash never leaves a half-written model behind.
// Throws ModelFileError if a tensor's value count does not match its shape, a caller
// key collides with format/format_version, or the file cannot be written.
void save_safetensors(const std::string& path, const TensorMap& tensors, const Metadata& metadata);

// Reads and validates the whole file. Throws ModelFileError for a missing or truncated
// file, a header that is not JSON or not the expected structure, a dtype other than F32,
// offsets that disagree with the shape, overlap, leave gaps or run past the end,
// non-string metadata values, missing format keys, or an unsupported format_version.
SafetensorsFile load_safetensors(const std::string& path);

}  // namespace usv::nn
