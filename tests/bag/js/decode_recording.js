// Decodes every message of a recording the way Foxglove does (@mcap/core indexed reader,
// omgidl schema -> @foxglove/omgidl-parser -> @foxglove/omgidl-serialization MessageReader named
// by the schema name) and prints {"topic": count, ...} as JSON. Exits non-zero on any failure.
"use strict";

const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");

(async () => {
  const buf = fs.readFileSync(process.argv[2]);
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, length) => buf.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers: await loadDecompressHandlers() });
  const decoders = new Map();
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema || schema.encoding !== "omgidl") throw new Error(`${channel.topic}: no omgidl schema`);
    decoders.set(id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
  }
  const counts = {};
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const value = decoders.get(message.channelId).readMessage(message.data);
    if (value === undefined || value === null) throw new Error(`${channel.topic}: decoded nothing`);
    counts[channel.topic] = (counts[channel.topic] || 0) + 1;
  }
  console.log(JSON.stringify(counts));
})().catch((e) => {
  console.error(`decode_recording: FAIL: ${e && e.stack ? e.stack : e}`);
  process.exit(1);
});
