// integration.tools.mcap_read, the reader's half: reads a run's recording.mcap with the MCAP
// project's own TypeScript reader (@mcap/core, not written here) and compares every message with
// the same run's timeseries.csv.
//
//   node read_recording.mjs RECORDING.mcap TIMESERIES.csv [HEARTBEATS.csv]
//
// Checks, each a failure with a message naming what differs:
//   - the stream reader walks every record with CRC validation on (chunk and summary CRCs);
//   - the indexed reader opens the summary: 5 channels with JSON schemas, statistics that agree
//     with the messages read, a "run" metadata record;
//   - each channel holds one message per CSV row, in row order, log time = t_s in ns;
//   - every field of every message equals its CSV column (CSV prints 9 significant digits, t_s
//     6 decimals; JSON null where the CSV has nan/inf), and no field is missing or extra;
//   - with HEARTBEATS.csv: a heli/heartbeat channel holding each of its lines once (matched by
//     service and seq), every field equal, log time = the heartbeat's sim_time_s; without it, no
//     such channel.
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";

const [file, csvFile, heartbeatsFile] = process.argv.slice(2);
if (!file || !csvFile) {
  console.error("usage: node read_recording.mjs RECORDING.mcap TIMESERIES.csv");
  process.exit(2);
}
const fail = (msg) => {
  console.error(`mcap_read: ${msg}`);
  process.exit(1);
};

// The CSV column of each JSON field, written out here and not derived from the writer's table,
// so that a field recorded under the wrong name or from the wrong row member fails.
const axes = (prefix, unit) => ({
  roll: `${prefix}_roll_${unit}`,
  pitch: `${prefix}_pitch_${unit}`,
  yaw: `${prefix}_yaw_${unit}`,
});
const inputs = (prefix) => ({
  collective: `${prefix}_collective_rad`,
  lon_cyclic: `${prefix}_lon_cyclic_rad`,
  lat_cyclic: `${prefix}_lat_cyclic_rad`,
  pedal: `${prefix}_pedal_rad`,
});
const EXPECTED = {
  "heli/attitude_reference": { reference_rad: axes("ref", "rad") },
  "heli/plant_state": {
    angle_rad: axes("angle", "rad"),
    euler_rate_radps: axes("euler_rate", "radps"),
    body_rate_radps: {
      p: "body_rate_roll_radps",
      q: "body_rate_pitch_radps",
      r: "body_rate_yaw_radps",
    },
    servo_rad: inputs("servo"),
    disturbance_torque_nm: { x: "dist_torque_x_nm", y: "dist_torque_y_nm", z: "dist_torque_z_nm" },
  },
  "heli/sensor_sample": { measured_rad: axes("measured", "rad") },
  "heli/actuator_command": { command_rad: inputs("cmd") },
  "heli/controller_telemetry": {
    ref_shaped_rad: axes("ref_shaped", "rad"),
    ref_shaped_rate_radps: axes("ref_shaped_rate", "radps"),
    angle_est_rad: axes("angle_est", "rad"),
    rate_est_radps: axes("rate_est", "radps"),
    disturbance_est_radps2: axes("disturbance_est", "radps2"),
    u0_radps2: axes("u0", "radps2"),
    u_radps2: axes("u", "radps2"),
  },
};

const bytes = new Uint8Array(readFileSync(file));
const decompressHandlers = { zstd: (buf) => decompress(buf) };

// 1. Every record, CRCs validated.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
const counts = { Chunk: 0, Message: 0, MessageIndex: 0, ChunkIndex: 0, Footer: 0 };
try {
  for (let r; (r = stream.nextRecord()); ) counts[r.type] = (counts[r.type] ?? 0) + 1;
} catch (e) {
  fail(`stream reader: ${e.message}`);
}
if (!stream.done()) fail("stream reader: the file ends inside a record");
if (counts.Footer !== 1) fail(`stream reader: ${counts.Footer} footers`);

// 2. The summary, through the index.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};
let reader;
try {
  reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
} catch (e) {
  fail(`indexed reader: ${e.message}`);
}
const HEARTBEAT = "heli/heartbeat";
const topics = [...reader.channelsById.values()].map((c) => c.topic).sort();
const want = Object.keys(EXPECTED).sort();
const wantAll = (heartbeatsFile ? [...want, HEARTBEAT] : want).sort();
if (JSON.stringify(topics) !== JSON.stringify(wantAll)) {
  fail(`channels ${JSON.stringify(topics)}, expected ${JSON.stringify(wantAll)}`);
}
for (const c of reader.channelsById.values()) {
  if (c.topic === HEARTBEAT) continue;
  const s = reader.schemasById.get(c.schemaId);
  if (!s || s.encoding !== "jsonschema" || c.messageEncoding !== "json") {
    fail(`${c.topic}: schema ${s?.encoding}, message encoding ${c.messageEncoding}`);
  }
  const schema = JSON.parse(new TextDecoder().decode(s.data));
  const fields = Object.keys(schema.properties).sort();
  const expected = ["t_s", ...Object.keys(EXPECTED[c.topic])].sort();
  if (JSON.stringify(fields) !== JSON.stringify(expected)) {
    fail(`${c.topic}: schema fields ${fields}, expected ${expected}`);
  }
}
if (reader.chunkIndexes.length === 0) fail("no chunk index");
const metadata = [];
for await (const m of reader.readMetadata({ name: "run" })) metadata.push(m);
if (metadata.length !== 1) fail(`${metadata.length} "run" metadata records`);

// 3. The CSV.
const lines = readFileSync(csvFile, "utf8").trimEnd().split("\n");
const header = lines[0].split(",");
const col = new Map(header.map((h, i) => [h, i]));
const rows = lines.slice(1).map((l) => l.split(","));
if (rows.length === 0) fail("the CSV has no rows");
const csvNumber = (text) => (/^-?(nan|inf)/i.test(text) ? null : Number(text));
const close = (json, csv, relative, absolute) =>
  json === null || csv === null
    ? json === csv
    : Math.abs(json - csv) <= relative * Math.max(Math.abs(json), Math.abs(csv)) + absolute;

// The heartbeats, keyed by service and seq (the channel is in log-time order, the CSV in the
// order the supervisor took them).
const HB_COUNTS = ["seq", "state", "loop_count", "deadline_missed", "rejected_inputs", "seq_gaps"];
const HB_REALS = { sim_time_s: 5e-7, period_p50_us: 5e-4, period_p99_us: 5e-4,
  period_max_us: 5e-4, latency_us: 5e-4 };
const heartbeats = new Map();
if (heartbeatsFile) {
  const hl = readFileSync(heartbeatsFile, "utf8").trimEnd().split("\n");
  const hc = new Map(hl[0].split(",").map((h, i) => [h, i]));
  for (const line of hl.slice(1)) {
    const f = line.split(",");
    heartbeats.set(`${f[hc.get("service")]}/${f[hc.get("seq")]}`, { f, hc });
  }
  if (heartbeats.size === 0) fail(`${heartbeatsFile} has no heartbeats`);
}
const STATES = ["starting", "ready", "running", "holding", "stopping", "armed"];
let heartbeatsSeen = 0;
const checkHeartbeat = (msg) => {
  const m = JSON.parse(new TextDecoder().decode(msg.data));
  const key = `${m.service}/${m.seq}`;
  const row = heartbeats.get(key);
  if (!row) fail(`heartbeat ${key}: not in ${heartbeatsFile} (or twice in the recording)`);
  heartbeats.delete(key);
  ++heartbeatsSeen;
  const { f, hc } = row;
  for (const k of HB_COUNTS) {
    if (m[k] !== Number(f[hc.get(k)])) fail(`heartbeat ${key}: ${k} ${m[k]}, CSV ${f[hc.get(k)]}`);
  }
  for (const [k, tol] of Object.entries(HB_REALS)) {
    if (!close(m[k], Number(f[hc.get(k)]), 0, tol)) {
      fail(`heartbeat ${key}: ${k} ${m[k]}, CSV ${f[hc.get(k)]}`);
    }
  }
  if (!close(m.taken_s, Number(f[hc.get("t_s")]), 0, 5e-7)) {
    fail(`heartbeat ${key}: taken_s ${m.taken_s}, CSV t_s ${f[hc.get("t_s")]}`);
  }
  if (m.state_name !== STATES[m.state]) fail(`heartbeat ${key}: state ${m.state} named ${m.state_name}`);
  if (msg.logTime !== BigInt(Math.round(m.sim_time_s * 1e9))) {
    fail(`heartbeat ${key}: log time ${msg.logTime} ns for sim_time_s ${m.sim_time_s}`);
  }
};

// 4. Every message against its row.
const seen = new Map(want.map((t) => [t, 0]));
let total = 0;
for await (const msg of reader.readMessages()) {
  const topic = reader.channelsById.get(msg.channelId).topic;
  if (topic === HEARTBEAT) {
    checkHeartbeat(msg);
    ++total;
    continue;
  }
  const i = seen.get(topic);
  seen.set(topic, i + 1);
  ++total;
  const where = `${topic} message ${i}`;
  if (i >= rows.length) fail(`${where}: more messages than the CSV's ${rows.length} rows`);
  const row = rows[i];
  const m = JSON.parse(new TextDecoder().decode(msg.data));
  const t = Number(row[col.get("t_s")]);
  if (!close(m.t_s, t, 0, 5e-7)) fail(`${where}: t_s ${m.t_s}, CSV ${t}`);
  if (msg.logTime !== BigInt(Math.round(m.t_s * 1e9))) {
    fail(`${where}: log time ${msg.logTime} ns for t_s ${m.t_s}`);
  }
  const groups = EXPECTED[topic];
  if (Object.keys(m).length !== Object.keys(groups).length + 1) {
    fail(`${where}: fields ${Object.keys(m)}`);
  }
  for (const [g, keys] of Object.entries(groups)) {
    if (typeof m[g] !== "object" || m[g] === null) fail(`${where}: no ${g}`);
    if (Object.keys(m[g]).length !== Object.keys(keys).length) {
      fail(`${where}: ${g} has ${Object.keys(m[g])}`);
    }
    for (const [k, column] of Object.entries(keys)) {
      if (!col.has(column)) fail(`the CSV has no column ${column}`);
      const csv = csvNumber(row[col.get(column)]);
      // %.9g: at most half a unit in the 9th significant digit.
      if (!(k in m[g]) || !close(m[g][k], csv, 5e-9, 1e-300)) {
        fail(`${where} (t = ${t} s): ${g}.${k} = ${m[g][k]}, CSV ${column} = ${csv}`);
      }
    }
  }
}
for (const [topic, n] of seen) {
  if (n !== rows.length) fail(`${topic}: ${n} messages, the CSV has ${rows.length} rows`);
}
if (heartbeats.size !== 0) {
  fail(`${heartbeats.size} heartbeats of ${heartbeatsFile} not in the recording, e.g. ` +
    [...heartbeats.keys()][0]);
}
const stats = reader.statistics;
if (!stats || stats.messageCount !== BigInt(total) || stats.channelCount !== wantAll.length) {
  fail(`statistics ${stats?.messageCount} messages / ${stats?.channelCount} channels, read ${total}`);
}
if (counts.Message !== total) fail(`stream reader saw ${counts.Message} messages, indexed ${total}`);
console.log(
  `mcap_read: ${total} messages on ${wantAll.length} channels in ${reader.chunkIndexes.length} ` +
    `zstd chunks (CRCs valid) equal the CSV's ${rows.length} rows` +
    (heartbeatsFile ? ` and ${heartbeatsSeen} heartbeats` : ""),
);
