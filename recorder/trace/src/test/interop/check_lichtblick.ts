// Opens format-2 traces as the Lichtblick viewer does and decodes them with its own loading code:
// parseChannel and loadDecompressHandlers of its package mcap-support, imported unchanged from a
// Lichtblick checkout by check-lichtblick.sh (which bundles this file with esbuild).
//
// The viewer reads a file through @mcap/core's indexed reader when the summary has chunk indexes and
// channels, and otherwise reads it from the start with the stream reader (a trace recorded without
// indexes, as the goldens are). This harness takes the same branch, then for every channel: parses it,
// decodes every message with the deserializer parseChannel returns, and emulates a seek: for times 0,
// 1/4, 1/2, 3/4 and the end, the latest message of each topic at or before that time (what the viewer
// backfills) is decoded again, and /foxglove/level, when the trace has it, must be among them.
//
// usage: node check_lichtblick.js TRACE...   (exit 1 with one line on the first failure)
import { McapIndexedReader, McapStreamReader, McapTypes } from "@mcap/core";
import * as fs from "fs";
import { loadDecompressHandlers } from "LICHTBLICK/packages/mcap-support/src/decompressHandlers";
import { parseChannel } from "LICHTBLICK/packages/mcap-support/src/parseChannel";

type Parsed = ReturnType<typeof parseChannel>;
interface Loaded {
  how: string;
  channels: Map<number, { topic: string; parsed: Parsed; schemaName: string }>;
  messages: Array<{ channelId: number; logTime: bigint; data: Uint8Array }>;
  /** The message count of the file's Statistics record. */
  expected: bigint | undefined;
}

function parse(channel: McapTypes.Channel, schema: McapTypes.Schema | undefined): Parsed {
  return parseChannel({
    messageEncoding: channel.messageEncoding,
    schema: schema == undefined ? undefined : { name: schema.name, encoding: schema.encoding, data: schema.data },
  });
}

async function load(path: string): Promise<Loaded> {
  const bytes = fs.readFileSync(path);
  const decompressHandlers = await loadDecompressHandlers();
  const reader = await McapIndexedReader.Initialize({
    readable: { size: async () => BigInt(bytes.length), read: async (o: bigint, l: bigint) => bytes.subarray(Number(o), Number(o + l)) },
    decompressHandlers,
  });
  const channels: Loaded["channels"] = new Map();
  const messages: Loaded["messages"] = [];
  if (reader.chunkIndexes.length > 0 && reader.channelsById.size > 0) {
    for (const ch of reader.channelsById.values()) {
      const schema = reader.schemasById.get(ch.schemaId);
      channels.set(ch.id, { topic: ch.topic, parsed: parse(ch, schema), schemaName: schema?.name ?? "" });
    }
    for await (const m of reader.readMessages()) {
      messages.push({ channelId: m.channelId, logTime: m.logTime, data: m.data });
    }
    return { how: "indexed reader", channels, messages, expected: reader.statistics?.messageCount };
  }
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const schemas = new Map<number, McapTypes.Schema>();
  let expected: bigint | undefined;
  for (let record; (record = stream.nextRecord()); ) {
    if (record.type === "Schema") {
      schemas.set(record.id, record);
    } else if (record.type === "Channel" && !channels.has(record.id)) {
      const schema = schemas.get(record.schemaId);
      channels.set(record.id, { topic: record.topic, parsed: parse(record, schema), schemaName: schema?.name ?? "" });
    } else if (record.type === "Statistics") {
      expected = record.messageCount;
    } else if (record.type === "Message") {
      messages.push({ channelId: record.channelId, logTime: record.logTime, data: record.data });
    }
  }
  if (!stream.done()) throw new Error("the stream reader did not reach the end of the file");
  return { how: "stream reader (no indexes)", channels, messages, expected };
}

const json = (value: unknown) => JSON.stringify(value, (_k, v) => (typeof v === "bigint" ? v.toString() : v));

async function check(path: string) {
  const { how, channels, messages, expected } = await load(path);
  console.log(`${path}: opened with the ${how}`);
  for (const c of channels.values()) {
    console.log(`  parsed ${c.topic} (${c.schemaName}): ${c.parsed.datatypes.size} datatypes`);
  }
  const counts = new Map<string, number>();
  const first = new Map<string, unknown>();
  for (const m of messages) {
    const c = channels.get(m.channelId)!;
    let value: unknown;
    try {
      value = c.parsed.deserialize(m.data);
    } catch (e) {
      throw new Error(`${path}: ${c.topic} message at ${m.logTime} ns does not decode: ${String(e)}`);
    }
    counts.set(c.topic, (counts.get(c.topic) ?? 0) + 1);
    if (!first.has(c.topic)) first.set(c.topic, value);
  }
  if (expected == undefined || BigInt(messages.length) !== expected) {
    throw new Error(`${path}: the viewer reads ${messages.length} messages but the file's statistics count ${expected}`);
  }
  const empty = [...channels.values()].filter((c) => !counts.has(c.topic)).map((c) => c.topic);
  console.log(`  decoded every message (${messages.length}, as the statistics count): ${json(Object.fromEntries(counts))}`
    + (empty.length > 0 ? `; no messages on ${empty.join(", ")}` : ""));
  const state = first.get("/state") as { bodies: unknown[] } | undefined;
  if (state) console.log(`  first /state body: ${json(state.bodies[0])}`);
  const contacts = [...messages].find((m) => channels.get(m.channelId)!.topic === "/foxglove/contacts"
    && (channels.get(m.channelId)!.parsed.deserialize(m.data) as { entities: Array<{ arrows: unknown[] }> }).entities[0]?.arrows.length);
  if (contacts) {
    const update = channels.get(contacts.channelId)!.parsed.deserialize(contacts.data) as { entities: Array<{ arrows: unknown[] }> };
    console.log(`  first /foxglove/contacts arrow: ${json(update.entities[0]!.arrows[0])}`);
  }
  const end = messages.reduce((t, m) => (m.logTime > t ? m.logTime : t), 0n);
  const hasLevel = [...channels.values()].some((c) => c.topic === "/foxglove/level");
  for (const quarter of [0n, 1n, 2n, 3n, 4n]) {
    const t = (end * quarter) / 4n;
    const latest = new Map<string, unknown>();
    for (const m of messages) {
      if (m.logTime <= t) {
        const c = channels.get(m.channelId)!;
        latest.set(c.topic, c.parsed.deserialize(m.data));
      }
    }
    if (hasLevel && !latest.has("/foxglove/level")) throw new Error(`${path}: after a seek to ${t} ns the level is not backfilled`);
    console.log(`  seek to ${t} ns: backfilled ${[...latest.keys()].sort().join(", ")}`);
  }
}

async function main(paths: string[]) {
  for (const path of paths) await check(path);
}

main(process.argv.slice(2)).catch((e: unknown) => {
  console.error(`check_lichtblick: ${e instanceof Error ? e.message : String(e)}`);
  process.exit(1);
});
