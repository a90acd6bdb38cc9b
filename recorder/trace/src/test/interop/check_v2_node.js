// Format-2 traces (docs/trace-format.md) through @mcap/core's indexed reader and protobufjs, run by
// TraceProtobufInteropTest: every message of every channel decoded with the schema embedded in the
// trace, the /input, /state, /events and /contacts values compared with EXPECTED (written by the Java reader),
// doubles by their IEEE 754 bits.
//
// usage: node check_v2_node.js TRACE EXPECTED.json [TRACE EXPECTED.json]...   (NODE_PATH: the modules)
"use strict";
const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");
const fzstd = require("fzstd");

function fail(message) {
  console.error("check_v2_node: " + message);
  process.exit(1);
}

const view = new DataView(new ArrayBuffer(8));
function bits(value) {
  view.setFloat64(0, value);
  return view.getBigUint64(0).toString(16).padStart(16, "0");
}

function u64hex(value) {
  return BigInt.asUintN(64, BigInt(value.toString())).toString(16).padStart(16, "0");
}

const TYPES = ["static", "dynamic", "kinematic"];

function checkState(path, m, want) {
  const where = `${path}: /state of update ${m.update}`;
  if (!want) fail(`${where}: not in the expected states`);
  if (u64hex(m.hash) !== want.hash) fail(`${where}: hash ${u64hex(m.hash)}, expected ${want.hash}`);
  if (m.bodies.length !== want.bodies.length) fail(`${where}: ${m.bodies.length} bodies, expected ${want.bodies.length}`);
  m.bodies.forEach((b, i) => {
    const w = want.bodies[i];
    const got = [b.x, b.y, b.angle, b.vx, b.vy, b.angular_velocity].map(bits);
    if (b.id !== w.id || b.role !== w.role || TYPES[b.type] !== w.type || got.join() !== w.bits.join()) {
      fail(`${where}: body ${b.id} (${b.role}) is ${got}, expected ${JSON.stringify(w)}`);
    }
  });
}

function checkEvent(path, m, expected) {
  const want = JSON.parse(expected);
  const where = `${path}: /events message of update ${m.update} (${m.kind})`;
  if (Number(want.update) !== Number(m.update) || want.kind !== m.kind) fail(`${where}: expected ${expected}`);
  const names = Object.keys(want).filter((k) => k !== "update" && k !== "kind" && !(k.endsWith("Bits") && (k.slice(0, -4) in want)));
  if (names.join() !== m.fields.map((f) => f.name).join()) fail(`${where}: fields differ from ${names}`);
  for (const f of m.fields) {
    let ok;
    if (f.value === "number") ok = bits(f.number) === want[f.name + "Bits"];
    else if (f.value === "point") ok = bits(f.point.x) === want[f.name].xBits && bits(f.point.y) === want[f.name].yBits;
    else if (f.value === "integer") ok = Number(f.integer) === want[f.name];
    else ok = f[f.value] === want[f.name];
    if (!ok) fail(`${where}: field ${f.name} differs from ${JSON.stringify(want[f.name])}`);
  }
}

function checkContacts(path, m, want) {
  const where = `${path}: /contacts of update ${m.update}`;
  if (!want) fail(`${where}: not in the expected contacts`);
  if (m.points.length !== want.points.length) fail(`${where}: ${m.points.length} points, expected ${want.points.length}`);
  m.points.forEach((p, i) => {
    const w = want.points[i];
    const got = [p.x, p.y, p.normal_x, p.normal_y, p.separation, p.normal_impulse, p.tangent_impulse].map(bits);
    if (p.body_a !== w.bodyA || p.role_a !== w.roleA || p.body_b !== w.bodyB || p.role_b !== w.roleB
        || got.join() !== w.bits.join()) {
      fail(`${where}: point ${i} is ${p.body_a} ${p.role_a} ${p.body_b} ${p.role_b} ${got}, expected ${JSON.stringify(w)}`);
    }
  });
}

async function check(path, expectedPath) {
  const expected = JSON.parse(fs.readFileSync(expectedPath, "utf8"));
  const states = new Map(expected.states.map((s) => [s.update, s]));
  const events = expected.events.slice();
  const contacts = new Map(expected.contacts.map((c) => [c.update, c]));
  const bytes = fs.readFileSync(path);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) },
  });
  const types = new Map();
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (channel.messageEncoding !== "protobuf" || schema.encoding !== "protobuf") fail(`${path}: ${channel.topic} is not protobuf`);
    const root = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data));
    types.set(channel.id, root.lookupType(schema.name));
  }
  const counts = {};
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const type = types.get(message.channelId);
    const decoded = type.toObject(type.decode(message.data), { longs: String, enums: Number, oneofs: true, defaults: true });
    counts[channel.topic] = (counts[channel.topic] || 0) + 1;
    if (channel.topic === "/state") {
      const key = Number(decoded.update);
      checkState(path, decoded, states.get(key));
      states.delete(key);
    } else if (channel.topic === "/input") {
      if (decoded.bits !== expected.inputs[Number(decoded.update) - 1]) fail(`${path}: /input of update ${decoded.update}`);
    } else if (channel.topic === "/contacts") {
      const key = Number(decoded.update);
      checkContacts(path, decoded, contacts.get(key));
      contacts.delete(key);
    } else if (channel.topic === "/events") {
      if (events.length === 0) fail(`${path}: more /events messages than expected`);
      checkEvent(path, decoded, events.shift());
    }
  }
  if (states.size !== 0 || events.length !== 0 || contacts.size !== 0) {
    fail(`${path}: ${states.size} states, ${events.length} events, ${contacts.size} contact messages not found`);
  }
  const total = Object.values(counts).reduce((a, b) => a + b, 0);
  if (BigInt(total) !== reader.statistics.messageCount) fail(`${path}: decoded ${total} of ${reader.statistics.messageCount}`);
  console.log(`${path}: ok, every message decoded: ${Object.keys(counts).sort().map((t) => `${t} ${counts[t]}`).join(", ")}`);
}

(async () => {
  const args = process.argv.slice(2);
  for (let i = 0; i < args.length; i += 2) await check(args[i], args[i + 1]);
  console.log(`${args.length / 2} traces checked with @mcap/core and protobufjs`);
})().catch((e) => fail(e.stack || String(e)));
