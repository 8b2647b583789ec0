// Reads an MCAP file with independent readers (@mcap/core's indexed and streaming readers, and
// Foxglove's ros2msg parser and CDR decoder, what Foxglove Studio itself uses) and prints what
// they found, one "key<TAB>value" line each, for record_mcap_test.cc to check:
//   header.profile, schema.<name>.encoding, channel.<topic>.{schema,encoding,qos},
//   stats.messages, stats.chunks, stats.count.<topic>, count.<topic> (messages read back),
//   first_hex.<topic>, first.<topic>.<field path>, last.<topic>.<field path>,
//   sequence_ok.<topic>, stream.<record type> (counts; the stream reader checks every CRC).
// Usage: NODE_PATH=<dir>/node_modules node read_mcap.cjs FILE
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

function out(key, value) {
  process.stdout.write(`${key}\t${typeof value === "string" ? value : JSON.stringify(value)}\n`);
}

function flatten(prefix, value, into) {
  if (value !== null && typeof value === "object" && !(value instanceof Uint8Array)) {
    const entries = Array.isArray(value) || ArrayBuffer.isView(value)
      ? Array.from(value).map((v, i) => [`[${i}]`, v])
      : Object.entries(value).map(([k, v]) => [`.${k}`, v]);
    for (const [k, v] of entries) flatten(prefix + k, v, into);
  } else {
    into.push([prefix, typeof value === "bigint" ? value.toString() : value]);
  }
}

async function main() {
  const path = process.argv[2];
  const bytes = new Uint8Array(fs.readFileSync(path));
  const reader = await McapIndexedReader.Initialize({
    readable: {
      size: async () => BigInt(bytes.length),
      read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
    },
  });
  out("header.profile", reader.header.profile);
  out("header.library", reader.header.library);
  const decoders = new Map();
  for (const s of reader.schemasById.values()) {
    out(`schema.${s.name}.encoding`, s.encoding);
    const text = new TextDecoder().decode(s.data);
    decoders.set(s.id, new MessageReader(parse(text, { ros2: true })));
  }
  const topics = new Map();
  for (const c of reader.channelsById.values()) {
    topics.set(c.id, c.topic);
    out(`channel.${c.topic}.schema`, reader.schemasById.get(c.schemaId).name);
    out(`channel.${c.topic}.encoding`, c.messageEncoding);
    out(`channel.${c.topic}.qos`, JSON.stringify(c.metadata.get("offered_qos_profiles") ?? ""));  // one line
  }
  out("stats.messages", reader.statistics.messageCount.toString());
  out("stats.chunks", reader.statistics.chunkCount);
  out("chunk_indexes", reader.chunkIndexes.length);
  for (const [id, n] of reader.statistics.channelMessageCounts)
    out(`stats.count.${topics.get(id)}`, n.toString());

  const counts = new Map(), last = new Map(), sequenceOk = new Map();
  for await (const m of reader.readMessages()) {
    const topic = topics.get(m.channelId);
    const n = (counts.get(topic) ?? 0) + 1;
    counts.set(topic, n);
    if (m.sequence !== n) sequenceOk.set(topic, false);
    const decoded = decoders.get(reader.channelsById.get(m.channelId).schemaId).readMessage(m.data);
    if (n === 1) {
      out(`first_hex.${topic}`, Buffer.from(m.data).toString("hex"));
      const fields = [];
      flatten("", decoded, fields);
      for (const [k, v] of fields) out(`first.${topic}${k}`, v);
    }
    last.set(topic, decoded);
  }
  for (const [topic, n] of counts) {
    out(`count.${topic}`, n);
    out(`sequence_ok.${topic}`, sequenceOk.get(topic) ?? true);
    const fields = [];
    flatten("", last.get(topic), fields);
    for (const [k, v] of fields) out(`last.${topic}${k}`, v);
  }

  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(bytes);
  const types = new Map();
  for (let r; (r = stream.nextRecord()) !== undefined;) types.set(r.type, (types.get(r.type) ?? 0) + 1);
  out("stream.done", stream.done());
  for (const [t, n] of types) out(`stream.${t}`, n);
}

main().catch((e) => {
  process.stderr.write(`read_mcap: ${e.stack ?? e}\n`);
  process.exit(1);
});
