// Decodes every message of a recording the way Foxglove does, from the schema text stored in the
// file: `ros2msg` schemas through @foxglove/rosmsg (parse, ROS 2 mode) and
// @foxglove/rosmsg2-serialization's MessageReader, `omgidl` ones through @foxglove/omgidl-parser
// and @foxglove/omgidl-serialization's MessageReader named by the schema name; the file through
// @mcap/core's indexed reader. Prints one JSON object: the header profile, the names of the
// Metadata records, per-topic counts, schema encodings and names, and the fields of every /usv/state
// message, the last /usv/fix and the last /usv/belief's geometry (for comparison with our own
// decoder). Exits non-zero on any failure.
"use strict";

const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader: IdlReader } = require("@foxglove/omgidl-serialization");
const { parse: parseMsg } = require("@foxglove/rosmsg");
const { MessageReader: Ros2Reader } = require("@foxglove/rosmsg2-serialization");

function decoderFor(channel, schema) {
  if (!schema) throw new Error(`${channel.topic}: no schema`);
  const text = new TextDecoder().decode(schema.data);
  if (schema.encoding === "ros2msg") return new Ros2Reader(parseMsg(text, { ros2: true }));
  if (schema.encoding === "omgidl") return new IdlReader(schema.name, parseIDL(text));
  throw new Error(`${channel.topic}: schema encoding ${schema.encoding}`);
}

(async () => {
  const buf = fs.readFileSync(process.argv[2]);
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, length) => buf.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers: await loadDecompressHandlers() });
  const decoders = new Map();
  const encodings = {};
  const types = {};
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    decoders.set(id, decoderFor(channel, schema));
    encodings[channel.topic] = schema.encoding;
    types[channel.topic] = schema.name;
  }
  const metadata = [];
  for await (const record of reader.readMetadata()) metadata.push(record.name);
  const counts = {};
  const states = [];
  let fix = null;
  let belief = null;
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const value = decoders.get(message.channelId).readMessage(message.data);
    if (value === undefined || value === null) throw new Error(`${channel.topic}: decoded nothing`);
    counts[channel.topic] = (counts[channel.topic] || 0) + 1;
    if (channel.topic.endsWith("usv/state")) states.push([value.episode, value.step, value.cell_x, value.cell_y]);
    if (channel.topic.endsWith("usv/belief")) {
      const { info, header } = value;
      belief = { width: info.width, height: info.height, resolution: info.resolution, origin_x: info.origin.position.x,
                 origin_y: info.origin.position.y, frame_id: header.frame_id, cells: value.data.length };
    }
    if (channel.topic.endsWith("usv/fix")) fix = { latitude: value.latitude, longitude: value.longitude, status: value.status.status };
  }
  console.log(JSON.stringify({ profile: reader.header.profile, metadata, counts, encodings, types, states, fix, belief }));
})().catch((e) => {
  console.error(`decode_recording: FAIL: ${e && e.stack ? e.stack : e}`);
  process.exit(1);
});
