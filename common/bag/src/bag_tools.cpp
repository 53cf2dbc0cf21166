#include "usv/bag/bag_tools.hpp"

#include <cstdio>
#include <stdexcept>

#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_reader.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace usv::bag {

BagInfo info(const std::string& path) {
  ReaderOptions options;
  options.verify_data_crc = false;  // info must stay a summary-only read on a complete file
  McapReader reader(path, options);
  const ScanReport& report = reader.report();

  BagInfo out;
  out.path = path;
  out.file_size = report.file_size;
  out.summary_present = report.summary_present;
  out.complete = report.complete;
  out.unreadable_bytes = report.unreadable_bytes;
  for (const ChunkIndex& ci : reader.chunk_indexes()) {
    ++out.chunk_count;
    ++out.chunks_by_compression[ci.compression];
    out.compressed_bytes += ci.compressed_size;
    out.uncompressed_bytes += ci.uncompressed_size;
  }

  std::map<std::uint16_t, std::uint64_t> counts;
  std::map<std::uint16_t, std::uint64_t> bytes;
  bool have_counts = false;
  bool have_bytes = false;
  if (reader.statistics()) {
    const Statistics& s = *reader.statistics();
    out.message_count = s.message_count;
    out.start_time = s.message_start_time;
    out.end_time = s.message_end_time;
    counts = s.channel_message_counts;
    have_counts = s.message_count == 0 || !counts.empty();
  }
  for (const Metadata& m : reader.read_metadata()) {
    if (m.name != kChannelBytesMetadataName) continue;
    try {
      for (const auto& [id, value] : m.metadata) {
        bytes[static_cast<std::uint16_t>(std::stoul(id))] = std::stoull(value);
      }
      have_bytes = true;
    } catch (const std::exception&) {
      bytes.clear();  // not ours after all: fall back to counting
    }
  }
  if (!have_counts || !have_bytes) {
    counts.clear();
    bytes.clear();
    out.message_count = 0;
    bool first = true;
    reader.for_each_message({}, ReadOrder::kFile, [&](const Channel& c, const Message& m) {
      ++counts[c.id];
      bytes[c.id] += m.data.size();
      ++out.message_count;
      if (first || m.log_time < out.start_time) out.start_time = m.log_time;
      if (first || m.log_time > out.end_time) out.end_time = m.log_time;
      first = false;
    });
  }
  out.duration = out.end_time - out.start_time;

  for (const auto& [id, channel] : reader.channels()) {
    ChannelInfo ci;
    ci.id = id;
    ci.topic = channel.topic;
    ci.message_encoding = channel.message_encoding;
    ci.metadata = channel.metadata;
    const auto schema = reader.schemas().find(channel.schema_id);
    if (schema != reader.schemas().end()) {
      ci.schema_name = schema->second.name;
      ci.schema_encoding = schema->second.encoding;
    }
    const auto count = counts.find(id);
    if (count != counts.end()) ci.message_count = count->second;
    const auto size = bytes.find(id);
    if (size != bytes.end()) ci.byte_size = size->second;
    out.channels.push_back(std::move(ci));
  }
  return out;
}

RecoverResult recover(const std::string& in_path, const std::string& out_path) {
  ReaderOptions reader_options;
  // Rescan even a complete file: its summary may be the very thing that is damaged.
  reader_options.force_linear_scan = true;
  McapReader reader(in_path, reader_options);

  RecoverResult result;
  result.input_was_complete = reader.report().complete;
  result.unreadable_bytes = reader.report().unreadable_bytes;
  result.stop_reason = reader.report().stop_reason;
  result.chunks_kept = reader.chunk_indexes().size();

  WriterOptions options;
  options.profile = reader.profile();
  if (!reader.chunk_indexes().empty()) {
    options.compression = compression_from_string(reader.chunk_indexes().front().compression);
  }
  // Written beside the target and renamed, so a failed recovery leaves no half file behind.
  const std::string tmp_path = out_path + ".recovering";
  try {
    McapWriter writer(tmp_path, options);
    for (const auto& [id, schema] : reader.schemas()) writer.add_schema(schema);
    for (const auto& [id, channel] : reader.channels()) {
      Channel c = channel;
      if (c.schema_id != 0 && reader.schemas().count(c.schema_id) == 0) c.schema_id = 0;
      writer.add_channel(c);
    }
    for (const Metadata& m : reader.read_metadata()) {
      if (m.name != kChannelBytesMetadataName) writer.add_metadata(m);
    }
    for (const Attachment& a : reader.read_attachments()) writer.add_attachment(a);
    reader.for_each_message({}, ReadOrder::kFile, [&](const Channel&, const Message& m) {
      writer.write(m);
      ++result.messages_kept;
    });
    writer.close();
  } catch (...) {
    std::remove(tmp_path.c_str());
    throw;
  }
  if (std::rename(tmp_path.c_str(), out_path.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    throw McapError(McapError::Kind::kIo, out_path, 0, "cannot rename recovered file into place");
  }
  return result;
}

}  // namespace usv::bag
