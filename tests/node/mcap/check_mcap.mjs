// Reads MCAP match logs written by legged-league's own writer with the
// reference TypeScript reader (@mcap/core, zstd by @foxglove/wasm-zstd) and
// checks every record against what the C++ side says it wrote.
//
//   node check_mcap.mjs --writer BIN --out DIR
//       runs `BIN DIR` (tests/unit/common/matchlog/write_fixture_logs.cpp),
//       which writes DIR/zstd.mcap, DIR/plain.mcap and DIR/expected.jsonl
//       ({"kind","tick","body"} per record), then checks both MCAP files;
//   node check_mcap.mjs --mcap FILE.mcap --jsonl FILE.jsonl
//       checks a match's MCAP log against the JSON-lines log of the same
//       match (an in-process match is the same match run after run);
//   node check_mcap.mjs --legged BIN --out DIR
//       plays one in-process match three times (`BIN match --in-process`:
//       no log, --log DIR/match.mcap, --log DIR/match.jsonl), checks that
//       the log changed nothing (the same truth_hash), that each robot's
//       belief is logged at least 5 times a simulated second, and the MCAP
//       log against the JSON-lines one as above.
//
// Checked, for each MCAP file: the header (library "legged-league"), one
// channel per record kind (topic = kind, message encoding "json") with its
// JSON Schema (encoding "jsonschema"); the summary (statistics: message,
// channel and chunk counts; per-channel message counts; chunk indexes); the
// indexed read (McapIndexedReader: every message, per channel in order,
// chunk CRCs checked) and the streamed read (McapStreamReader: every record
// in file order, log times never decreasing, sequence numbers per channel
// from 0); every message is JSON, validates against its channel's schema
// and equals the expected body; its log time is its tick * 40 ms.
// Any difference prints what and where and exits 1.
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { isDeepStrictEqual } from "node:util";

const kTickNs = 40_000_000n;
const kKinds = ["meta", "truth", "game_state", "event", "robot_status"];

let McapIndexedReader, McapStreamReader, zstd;
try {
  ({ McapIndexedReader, McapStreamReader } = await import("@mcap/core"));
  zstd = (await import("@foxglove/wasm-zstd")).default;
  await zstd.isLoaded;
} catch (e) {
  console.error(`error: check_mcap: cannot load @mcap/core or @foxglove/wasm-zstd (${e.message});` +
    " `./run test` installs them (npm ci in the build tree)");
  process.exit(1);
}

const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  return ok;
}

function args() {
  const out = {};
  const argv = process.argv.slice(2);
  for (let i = 0; i + 1 < argv.length; i += 2) out[argv[i].replace(/^--/, "")] = argv[i + 1];
  return out;
}

// A small JSON Schema checker for the keywords the log's schemas use:
// type, properties, required, items, minItems, maxItems, enum.
function validate(schema, value, path, errors) {
  const types = { object: (v) => v !== null && typeof v === "object" && !Array.isArray(v), array: Array.isArray,
    number: (v) => typeof v === "number", integer: Number.isInteger, string: (v) => typeof v === "string",
    boolean: (v) => typeof v === "boolean" };
  if (schema.type && !types[schema.type](value)) {
    errors.push(`${path}: ${JSON.stringify(value)} is not of type ${schema.type}`);
    return;
  }
  if (schema.enum && !schema.enum.includes(value)) errors.push(`${path}: ${JSON.stringify(value)} is not one of ${schema.enum}`);
  if (schema.type === "object") {
    for (const key of schema.required ?? []) if (!(key in value)) errors.push(`${path}: no "${key}"`);
    for (const [key, sub] of Object.entries(schema.properties ?? {})) {
      if (key in value) validate(sub, value[key], `${path}.${key}`, errors);
    }
  }
  if (schema.type === "array") {
    if (schema.minItems !== undefined && value.length < schema.minItems) errors.push(`${path}: fewer than ${schema.minItems} items`);
    if (schema.maxItems !== undefined && value.length > schema.maxItems) errors.push(`${path}: more than ${schema.maxItems} items`);
    if (schema.items) value.forEach((v, i) => validate(schema.items, v, `${path}[${i}]`, errors));
  }
}

const decompressHandlers = { zstd: (buffer, size) => zstd.decompress(buffer, Number(size)) };

// The channels and schemas every log has, by channel id.
function checkChannels(name, channelsById, schemasById) {
  const topics = [...channelsById.values()].map((c) => c.topic).sort();
  check(isDeepStrictEqual(topics, [...kKinds].sort()), `${name}: channels ${topics}, want one per kind ${kKinds}`);
  const schemaOf = new Map();
  for (const c of channelsById.values()) {
    check(c.messageEncoding === "json", `${name}: channel ${c.topic}: message encoding ${c.messageEncoding}`);
    const s = schemasById.get(c.schemaId);
    if (!check(s !== undefined, `${name}: channel ${c.topic}: no schema ${c.schemaId}`)) continue;
    check(s.encoding === "jsonschema", `${name}: schema ${s.name}: encoding ${s.encoding}`);
    check(s.name === `legged.matchlog.${c.topic}`, `${name}: schema name ${s.name} for channel ${c.topic}`);
    let parsed;
    try {
      parsed = JSON.parse(new TextDecoder().decode(s.data));
    } catch (e) {
      check(false, `${name}: schema ${s.name} is not JSON: ${e.message}`);
      continue;
    }
    check(parsed.type === "object" && parsed.properties && Array.isArray(parsed.required),
      `${name}: schema ${s.name} does not describe an object with properties`);
    schemaOf.set(c.id, parsed);
  }
  return schemaOf;
}

function checkMessage(name, topic, schema, message, want, where) {
  let body;
  try {
    body = JSON.parse(new TextDecoder().decode(message.data));
  } catch (e) {
    check(false, `${name}: ${where}: ${topic} message is not JSON: ${e.message}`);
    return;
  }
  if (schema) {
    const errors = [];
    validate(schema, body, topic, errors);
    check(errors.length === 0, `${name}: ${where}: does not match its schema: ${errors.slice(0, 3).join("; ")}`);
  }
  if (!want) return;
  check(topic === want.kind, `${name}: ${where}: topic ${topic}, want ${want.kind}`);
  check(message.logTime === BigInt(want.tick) * kTickNs, `${name}: ${where}: log time ${message.logTime}, want tick ${want.tick}`);
  check(message.publishTime === message.logTime, `${name}: ${where}: publish time ${message.publishTime} != log time`);
  check(isDeepStrictEqual(body, want.body),
    `${name}: ${where}: body ${JSON.stringify(body).slice(0, 200)} != ${JSON.stringify(want.body).slice(0, 200)}`);
}

async function checkIndexed(name, bytes, expected) {
  const readable = {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  check(reader.header.library === "legged-league", `${name}: header library ${reader.header.library}`);
  check(reader.header.profile === "", `${name}: header profile ${reader.header.profile}`);
  const schemaOf = checkChannels(name, reader.channelsById, reader.schemasById);
  const stats = reader.statistics;
  if (check(stats !== undefined, `${name}: no Statistics in the summary`)) {
    check(stats.messageCount === BigInt(expected.length), `${name}: statistics: ${stats.messageCount} messages, want ${expected.length}`);
    check(stats.channelCount === kKinds.length, `${name}: statistics: ${stats.channelCount} channels`);
    check(stats.schemaCount === kKinds.length, `${name}: statistics: ${stats.schemaCount} schemas`);
    check(stats.chunkCount === reader.chunkIndexes.length, `${name}: statistics: ${stats.chunkCount} chunks, ${reader.chunkIndexes.length} chunk indexes`);
    for (const c of reader.channelsById.values()) {
      const want = expected.filter((r) => r.kind === c.topic).length;
      check(stats.channelMessageCounts.get(c.id) === BigInt(want),
        `${name}: statistics: ${stats.channelMessageCounts.get(c.id)} ${c.topic} messages, want ${want}`);
    }
  }
  for (const op of [3, 4, 8, 11]) check(reader.summaryOffsetsByOpcode.has(op), `${name}: no SummaryOffset for opcode ${op}`);
  // Indexed: messages come by log time, and per channel in the order written.
  const byKind = new Map(kKinds.map((k) => [k, expected.filter((r) => r.kind === k)]));
  const seen = new Map(kKinds.map((k) => [k, 0]));
  let n = 0;
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const topic = reader.channelsById.get(m.channelId).topic;
    const i = seen.get(topic);
    seen.set(topic, i + 1);
    checkMessage(name, topic, schemaOf.get(m.channelId), m, byKind.get(topic)[i], `indexed ${topic} #${i}`);
    ++n;
  }
  check(n === expected.length, `${name}: the indexed read gave ${n} messages, want ${expected.length}`);
  return reader.chunkIndexes.length;
}

function checkStreamed(name, bytes, expected) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const channels = new Map();
  const schemas = new Map();
  const sequences = new Map();
  let i = 0;
  let lastTime = 0n;
  let record;
  let sawFooter = false;
  let sawDataEnd = false;
  while ((record = reader.nextRecord())) {
    if (record.type === "Schema") schemas.set(record.id, record);
    if (record.type === "Channel") channels.set(record.id, record);
    if (record.type === "DataEnd") sawDataEnd = true;
    if (record.type === "Footer") sawFooter = true;
    if (record.type !== "Message") continue;
    const topic = channels.get(record.channelId).topic;
    check(record.logTime >= lastTime, `${name}: message ${i}: log time ${record.logTime} after ${lastTime}`);
    lastTime = record.logTime;
    const seq = sequences.get(topic) ?? 0;
    check(record.sequence === seq, `${name}: message ${i}: ${topic} sequence ${record.sequence}, want ${seq}`);
    sequences.set(topic, seq + 1);
    checkMessage(name, topic, null, record, expected[i], `message ${i}`);
    ++i;
  }
  check(reader.done() && sawFooter && sawDataEnd, `${name}: the stream did not end with DataEnd, Footer and the magic`);
  check(i === expected.length, `${name}: the streamed read gave ${i} messages, want ${expected.length}`);
  checkChannels(name, channels, schemas);
}

async function checkFile(path, expected, minChunks) {
  const bytes = new Uint8Array(readFileSync(path));
  let chunks = 0;
  try {
    chunks = await checkIndexed(path, bytes, expected);
    checkStreamed(path, bytes, expected);
  } catch (e) {
    check(false, `${path}: the reference reader refused it: ${e.message}`);
  }
  check(chunks >= minChunks, `${path}: ${chunks} chunks, want at least ${minChunks}`);
  console.log(`${path}: ${expected.length} messages in ${chunks} chunks read`);
}

function readLines(path) {
  return readFileSync(path, "utf8").split("\n").filter((l) => l.length > 0).map((l) => JSON.parse(l));
}

// A JSON-lines log as expected records: a line is the body with its kind;
// its tick is the body's (game.tick for game_state, 0 for meta), which is
// the log time of every record of a match whose beliefs are logged at
// their own tick, as an in-process match's are.
function jsonLinesLog(path) {
  return readLines(path).map(({ kind, ...body }) => ({
    kind, body, tick: kind === "meta" ? 0 : kind === "game_state" ? body.game.tick : body.tick,
  }));
}

const a = args();
if (a.writer && a.out) {
  execFileSync(a.writer, [a.out], { stdio: "inherit" });
  const expected = readLines(`${a.out}/expected.jsonl`);
  check(expected.length > 0 && kKinds.every((k) => expected.some((r) => r.kind === k)), "the fixture lacks a record kind");
  await checkFile(`${a.out}/zstd.mcap`, expected, 3);
  await checkFile(`${a.out}/plain.mcap`, expected, 3);
} else if (a.mcap && a.jsonl) {
  await checkFile(a.mcap, jsonLinesLog(a.jsonl), 1);
} else if (a.legged && a.out) {
  const hashes = [];
  for (const log of ["", "match.mcap", "match.jsonl"]) {
    const result = `${a.out}/result${log ? "-" + log : ""}.json`;
    const argv = ["match", "--in-process", "--half", "30", "--seed", "3", "--camera", "blobs", "--quiet",
      "--result", result];
    if (log) argv.push("--log", `${a.out}/${log}`);
    execFileSync(a.legged, argv, { stdio: "inherit" });
    hashes.push(JSON.parse(readFileSync(result, "utf8")).truth_hash);
  }
  check(hashes[0] === hashes[1] && hashes[0] === hashes[2], `truth_hash without a log, with .mcap, with .jsonl: ${hashes}`);
  const expected = jsonLinesLog(`${a.out}/match.jsonl`);
  const truths = expected.filter((r) => r.kind === "truth").length;
  check(expected[0]?.kind === "meta", "the log does not start with its meta record");
  for (let id = 0; id < 6; ++id) {
    const n = expected.filter((r) => r.kind === "robot_status" && r.body.id === id).length;
    check(n >= 5 * truths * 0.04, `robot ${id}: ${n} beliefs logged in ${truths} ticks, want at least 5 a second`);
  }
  await checkFile(`${a.out}/match.mcap`, expected, 1);
} else {
  console.error("usage: check_mcap.mjs --writer BIN --out DIR | --mcap FILE.mcap --jsonl FILE.jsonl |" +
    " --legged BIN --out DIR");
  process.exit(2);
}
if (failures.length > 0) {
  for (const f of failures.slice(0, 20)) console.error(`FAIL ${f}`);
  console.error(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log("all records match");
