// Reads an MCAP file written by usv-planning with the official @mcap/core readers (indexed and
// streaming, CRCs validated) and decodes every message with @foxglove/omgidl-serialization, the
// path Foxglove takes for `omgidl` schemas. Compares each decoded field with the expected JSON
// the C++ test wrote. Exits non-zero with a message on the first difference.
"use strict";

const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");

function fail(message) {
  console.error(`check_mcap: FAIL: ${message}`);
  process.exit(1);
}

// Decoded values -> JSON-comparable values: BigInt as decimal strings (uint64 does not fit a
// double), typed arrays as plain arrays.
function normalise(value) {
  if (typeof value === "bigint") return value.toString();
  if (ArrayBuffer.isView(value)) return Array.from(value, normalise);
  if (Array.isArray(value)) return value.map(normalise);
  if (value !== null && typeof value === "object") {
    const out = {};
    for (const key of Object.keys(value)) out[key] = normalise(value[key]);
    return out;
  }
  return value;
}

function compare(actual, expected, path) {
  if (Array.isArray(expected)) {
    if (!Array.isArray(actual)) fail(`${path}: expected an array, got ${JSON.stringify(actual)}`);
    if (actual.length !== expected.length) {
      fail(`${path}: expected ${expected.length} elements, got ${actual.length}`);
    }
    expected.forEach((e, i) => compare(actual[i], e, `${path}[${i}]`));
    return 1;
  }
  if (expected !== null && typeof expected === "object") {
    if (actual === null || typeof actual !== "object") fail(`${path}: expected an object`);
    const ek = Object.keys(expected).sort();
    const ak = Object.keys(actual).sort();
    if (JSON.stringify(ek) !== JSON.stringify(ak)) {
      fail(`${path}: fields ${JSON.stringify(ak)} differ from ${JSON.stringify(ek)}`);
    }
    let n = 0;
    for (const k of ek) n += compare(actual[k], expected[k], `${path}.${k}`);
    return n;
  }
  if (actual !== expected) {
    fail(`${path}: expected ${JSON.stringify(expected)}, got ${JSON.stringify(actual)}`);
  }
  return 1;
}

function decoderFor(schema) {
  if (schema.encoding !== "omgidl") fail(`schema ${schema.name} has encoding ${schema.encoding}`);
  const definitions = parseIDL(new TextDecoder().decode(schema.data));
  return new MessageReader(schema.name, definitions);
}

async function main() {
  const [file, expectedPath] = process.argv.slice(2);
  const expected = JSON.parse(fs.readFileSync(expectedPath, "utf8"));
  const bytes = fs.readFileSync(file);
  const decompressHandlers = await loadDecompressHandlers();

  // Indexed reader: footer, summary, chunk indexes, message indexes.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  if (reader.header.library !== expected.library) {
    fail(`header library ${reader.header.library}, expected ${expected.library}`);
  }
  if (reader.chunkIndexes.length < expected.min_chunks) {
    fail(`${reader.chunkIndexes.length} chunks, expected at least ${expected.min_chunks}`);
  }
  for (const ci of reader.chunkIndexes) {
    if (ci.compression !== expected.compression) {
      fail(`chunk compression '${ci.compression}', expected '${expected.compression}'`);
    }
  }
  const decoders = new Map();
  for (const [id, schema] of reader.schemasById) decoders.set(id, decoderFor(schema));
  for (const [, channel] of reader.channelsById) {
    const want = expected.channels[channel.topic];
    if (!want) fail(`unexpected channel ${channel.topic}`);
    if (channel.messageEncoding !== "cdr") fail(`${channel.topic}: encoding ${channel.messageEncoding}`);
    const schema = reader.schemasById.get(channel.schemaId);
    if (schema.name !== want.schema_name) fail(`${channel.topic}: schema name ${schema.name}`);
    for (const [k, v] of Object.entries(want.metadata)) {
      if (channel.metadata.get(k) !== v) fail(`${channel.topic}: metadata ${k}=${channel.metadata.get(k)}`);
    }
  }

  let index = 0;
  let fields = 0;
  for await (const message of reader.readMessages()) {
    const want = expected.messages[index];
    if (!want) fail(`more messages than the ${expected.messages.length} written`);
    const channel = reader.channelsById.get(message.channelId);
    if (channel.topic !== want.topic) fail(`message ${index}: topic ${channel.topic}, expected ${want.topic}`);
    if (message.logTime.toString() !== want.log_time) fail(`message ${index}: log_time ${message.logTime}`);
    const decoded = normalise(decoders.get(channel.schemaId).readMessage(message.data));
    fields += compare(decoded, want.fields, `message ${index} (${want.topic})`);
    ++index;
  }
  if (index !== expected.messages.length) fail(`read ${index} messages, wrote ${expected.messages.length}`);

  // Streaming reader: a linear parse of every record with chunk CRC validation.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let streamed = 0;
  let sawFooter = false;
  for (let record; (record = stream.nextRecord()); ) {
    if (record.type === "Message") ++streamed;
    if (record.type === "Footer") sawFooter = true;
  }
  if (!stream.done() || !sawFooter) fail("stream reader did not reach the footer");
  if (streamed !== expected.messages.length) fail(`stream reader saw ${streamed} messages`);

  // The finding the README records: the root type must be named with `::`, not ROS's `/`.
  const someSchema = reader.schemasById.values().next().value;
  const rosName = someSchema.name.split("::").join("/");
  let rosNameRejected = false;
  try {
    new MessageReader(rosName, parseIDL(new TextDecoder().decode(someSchema.data)));
  } catch (e) {
    rosNameRejected = true;
  }
  console.log(
    `check_mcap: OK ${file}: ${index} messages, ${fields} fields matched, ` +
      `${reader.chunkIndexes.length} chunks '${expected.compression}', ` +
      `ROS-style root name ${rosNameRejected ? "rejected" : "accepted"} by MessageReader`,
  );
}

main().catch((e) => fail(e && e.stack ? e.stack : String(e)));
