// A recording of the sim robot made by conbe-record (tests/replay/record writes it), read by
// Foxglove's own MCAP library and CDR decoder, with nothing of conbe's reader:
//   every record parses and every CRC checks (chunks by @mcap/core's stream reader, the summary by its
//   indexed reader, the data section's against DataEnd here), the counts per channel agree between
//   the statistics and the messages, and each message decoded with @foxglove/rosmsg2-serialization
//   from the file's own ros2msg schema equals what conbe's runtime decodes from the same bytes
//   (conbe-mcap cat --json: Fast DDS's generated types, i.e. the values as they were published).
// A recording whose recorder was SIGKILLed and then `conbe-record --recover`ed reads the same way.
// Run by ctest: node mcap_recording.test.js BIN_DIR RECORDING RECOVERED
"use strict";
const assert = require("node:assert/strict");
const fs = require("node:fs");
const { execFileSync } = require("node:child_process");
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const { parse } = require("@foxglove/rosmsg");
const { crc32 } = require("@foxglove/crc");
const fzstd = require("fzstd");

const [binDir, recording, recovered] = process.argv.slice(2);
const decompressHandlers = { zstd: (buffer) => fzstd.decompress(buffer) };

function streamRead(file) {
  const bytes = fs.readFileSync(file);
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const records = [];
  for (let r; (r = reader.nextRecord()); ) records.push(r);
  assert.ok(reader.done(), `${file}: the stream reader did not reach the end`);
  const types = records.map((r) => r.type);
  assert.equal(types[0], "Header");
  assert.equal(records[0].profile, "ros2");
  assert.equal(types[types.length - 1], "Footer");
  // DataEnd's CRC: every byte from the magic up to the DataEnd record, which is the record just
  // before the summary: find it from the end (opcode 0x0f, length 4, crc, then the summary).
  const dataEnd = records.find((r) => r.type === "DataEnd");
  assert.ok(dataEnd, `${file}: no DataEnd`);
  const summaryStart = Number(records[records.length - 1].summaryStart);
  const dataEndAt = summaryStart - 13;
  assert.equal(bytes[dataEndAt], 0x0f, `${file}: DataEnd is not just before the summary`);
  assert.equal(crc32(bytes.subarray(0, dataEndAt)), dataEnd.dataSectionCrc, `${file}: data section CRC`);
  return { bytes, records };
}

async function indexedRead(bytes) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  return McapIndexedReader.Initialize({ readable, decompressHandlers });  // checks the summary CRC
}

function plain(value) {
  if (typeof value === "bigint") return Number(value);
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === "object") return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  return value;
}

// Every field conbe's JSON has equals the decoded field (conbe prints a NaN as null).
function assertSameFields(ours, theirs, where) {
  if (ours === null && typeof theirs === "number" && Number.isNaN(theirs)) return;
  if (ours && typeof ours === "object") {
    assert.ok(theirs && typeof theirs === "object", `${where}: not an object in the decoded message`);
    for (const [k, v] of Object.entries(ours)) {
      assert.ok(k in theirs, `${where}.${k}: missing in the decoded message`);
      assertSameFields(v, theirs[k], `${where}.${k}`);
    }
    return;
  }
  assert.equal(theirs, ours, where);
}

async function check(file, comparedTopics) {
  const { bytes, records } = streamRead(file);
  const schemas = new Map(records.filter((r) => r.type === "Schema").map((s) => [s.id, s]));
  const channels = new Map(records.filter((r) => r.type === "Channel").map((c) => [c.id, c]));
  const streamed = new Map();
  for (const m of records.filter((r) => r.type === "Message")) streamed.set(m.channelId, (streamed.get(m.channelId) || 0) + 1);

  const indexed = await indexedRead(bytes);
  assert.ok(indexed.statistics, `${file}: no statistics`);
  const counts = new Map();
  const readers = new Map();
  const decoded = new Map();  // topic -> decoded messages in log time order
  for await (const m of indexed.readMessages()) {
    counts.set(m.channelId, (counts.get(m.channelId) || 0) + 1);
    const channel = indexed.channelsById.get(m.channelId);
    if (!comparedTopics.includes(channel.topic)) continue;
    const schema = indexed.schemasById.get(channel.schemaId);
    assert.equal(schema.encoding, "ros2msg");
    assert.equal(channel.messageEncoding, "cdr");
    if (!readers.has(channel.id)) readers.set(channel.id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
    if (!decoded.has(channel.topic)) decoded.set(channel.topic, []);
    decoded.get(channel.topic).push(plain(readers.get(channel.id).readMessage(m.data)));
  }
  for (const [id, channel] of channels) {
    assert.ok(schemas.has(channel.schemaId), `${channel.topic}: no schema`);
    const stat = Number(indexed.statistics.channelMessageCounts.get(id) || 0n);
    assert.equal(counts.get(id) || 0, stat, `${file} ${channel.topic}: indexed messages vs statistics`);
    assert.equal(streamed.get(id) || 0, stat, `${file} ${channel.topic}: streamed messages vs statistics`);
  }
  for (const topic of comparedTopics) {
    const ours = execFileSync(`${binDir}/conbe-mcap`, ["cat", file, "--topic", topic, "--json"], { encoding: "utf8", maxBuffer: 1 << 30 })
      .trim().split("\n").filter((l) => l).map((l) => JSON.parse(l).message);
    const theirs = decoded.get(topic) || [];
    assert.ok(ours.length > 0, `${file}: nothing on ${topic}`);
    assert.equal(theirs.length, ours.length, `${file} ${topic}: message count`);
    ours.forEach((o, i) => assertSameFields(o, theirs[i], `${topic}[${i}]`));
  }
  return { channels: channels.size, messages: Number(indexed.statistics.messageCount) };
}

(async () => {
  const topics = ["/conbe/features/hand", "/conbe/dopamine", "/conbe/motivation", "/conbe/emotion", "/conbe/behavior",
                  "/conbe/joint_targets/arm"];
  const full = await check(recording, topics);
  console.log(`ok: ${recording}: ${full.messages} messages on ${full.channels} channels; ${topics.length} topics decoded equal`);
  const part = await check(recovered, ["/conbe/features/hand"]);
  assert.ok(part.messages > 0 && part.messages < full.messages * 2, "the recovered recording");
  console.log(`ok: ${recovered}: ${part.messages} messages on ${part.channels} channels`);
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
