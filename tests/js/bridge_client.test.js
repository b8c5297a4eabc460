// conbe-bridge through Foxglove's own client (npm @foxglove/ws-protocol) and decoder
// (@foxglove/rosmsg2-serialization): a bridge of its own (as on a monitoring host) and the sim robot
// (bringup/sim.yaml, whose own bridge takes a free port) replaying condition 1; the client lists the
// channels, subscribes to EmotionState, JointState and
// Features, decodes them with the advertised ros2msg schemas, and each decoded message equals what
// `conbe-monitor echo --json` printed for the same frame (same seq; JointState: same stamp);
// getParameters answers every component's declared parameters; both bridges are on /diagnostics; the
// Foxglove layout (bringup/foxglove/conbe.json) names only advertised topics and their fields.
// When the robot stops, its channels are unadvertised.
// Run by ctest: with_test_domain node bridge_client.test.js BIN_DIR SOURCE_DIR BUILD_DIR
"use strict";
const assert = require("node:assert/strict");
const path = require("node:path");
const { parse } = require("@foxglove/rosmsg");
const { layoutReferences } = require("./foxglove_layout.js");
const r = require("./robot_run.js");

const kTopics = {
  "/conbe/emotion": { echo: "emotion", schema: "conbe_msgs/msg/EmotionState", key: (m) => `${m.frame.seq}` },
  "/conbe/features/hand": { echo: "features/hand", schema: "conbe_msgs/msg/Features", key: (m) => `${m.frame.seq}` },
  "/conbe/joint_states": { echo: "joint_states", schema: "sensor_msgs/msg/JointState", key: (m) => `${m.header.stamp.sec}.${m.header.stamp.nanosec}` },
};

/// getParameters and its answer (the parameterValues of the same id).
function getParameters(client, names, id) {
  return new Promise((resolve) => {
    const answer = (m) => {
      if (m.id !== id) return;
      client.off("parameterValues", answer);
      resolve(m);
    };
    client.on("parameterValues", answer);
    client.getParameters(names, id);
  });
}

async function main() {
  const dir = r.tmpDir("bridge-client");
  const echoes = Object.fromEntries(Object.entries(kTopics).map(([topic, t]) => [topic, r.echo(dir, t.echo)]));
  const own = await r.startBridge(dir);
  const client = r.connect(own.port);
  const robot = await r.startRobot(dir);
  const info = await client.opened;
  assert.ok(info.capabilities.includes("time"), "serverInfo declares time");
  assert.ok(!info.capabilities.includes("clientPublish"), "read-only by default");

  const received = Object.fromEntries(Object.keys(kTopics).map((t) => [t, new Map()]));
  const trailing = [];
  let times = [];
  client.on("time", (t) => times.push(t.timestamp));
  for (const [topic, t] of Object.entries(kTopics)) {
    const { channel } = await r.subscribeDecoded(client, topic, (m, _logTime, { unread, padding }) => {
      received[topic].set(t.key(r.plain(m)), r.plain(m));
      // Fast DDS 2.9 pads the payload to a multiple of 4 without declaring it in the options (features
      // end in a boolean: 3 bytes); anything more would be schema and payload disagreeing.
      if (unread !== padding && !(unread < 4 && padding === 0)) trailing.push(`${topic}: ${unread} bytes unread, ${padding} of padding`);
    });
    assert.equal(channel.schemaName, t.schema, topic);
  }
  // Every topic of the graph is advertised, /diagnostics included, each with its schema. Each as
  // discovery shows its writer: a component's writers may come a moment apart (the channels above
  // were there while /conbe/behavior, whose map was, was not yet, once in a full run).
  for (const t of ["/conbe/dopamine", "/conbe/motivation", "/conbe/behavior", "/conbe/joint_targets/arm", "/conbe/servo_states", "/diagnostics"])
    await r.waitFor(`${t} advertised`, () => [...client.channels.values()].some((c) => c.topic === t), 60000);
  for (const c of client.channels.values()) assert.ok(c.schema.length > 0 && c.schemaEncoding === "ros2msg", c.topic);

  // The Foxglove layout (bringup/foxglove/conbe.json): every panel the tree places is configured, and
  // every topic a panel names is one the robot advertises, with the message field the panel reads.
  const layout = layoutReferences(path.join(r.sourceDir, "bringup/foxglove/conbe.json"));
  for (const p of layout.panels) assert.ok(layout.configured.includes(p), `the layout places ${p}, which it does not configure`);
  assert.ok(layout.refs.some((ref) => ref.topic === "/conbe/image/head"), "the layout has a head camera panel");
  const channelOf = (topic) => [...client.channels.values()].find((c) => c.topic === topic);
  await r.waitFor("every topic the layout names advertised", () => layout.refs.every((ref) => channelOf(ref.topic)), 60000)
    .catch(() => assert.fail(`the layout names topics the robot does not advertise: ${[...new Set(layout.refs.filter((ref) => !channelOf(ref.topic)).map((ref) => `${ref.topic} (${ref.panel})`))].join(", ")}`));
  for (const ref of layout.refs.filter((x) => x.field)) {
    const fields = parse(channelOf(ref.topic).schema, { ros2: true })[0].definitions.map((d) => d.name);
    assert.ok(fields.includes(ref.field), `${ref.panel}: ${ref.topic} has no field ${ref.field} (has ${fields.join(", ")})`);
  }
  console.log(`layout: ${layout.panels.length} panels, ${new Set(layout.refs.map((x) => x.topic)).size} topics, all advertised`);

  // Every component's declared parameters, read-only (the runtime publishes them latched on
  // `parameters`): the values they run with, from bringup/config and sim.yaml's overrides.
  const wanted = ["/motion/min_rate_hz", "/motion/link_lengths_m", "/cognition/similarity_width", "/replay/publish_image", "/bridge/bind_port"];
  let parameters = new Map();
  for (let i = 0; i < 100 && !wanted.every((n) => parameters.has(n)); ++i) {
    if (i) await r.sleep(200);
    const answer = await getParameters(client, [], "all");
    parameters = new Map(answer.parameters.map((p) => [p.name, p.value]));
  }
  for (const n of wanted) assert.ok(parameters.has(n), `getParameters has ${n} (has ${[...parameters.keys()].join(", ")})`);
  assert.equal(parameters.get("/motion/min_rate_hz"), 10.0);
  assert.deepEqual(parameters.get("/motion/link_lengths_m"), [0.06, 0.12, 0.06, 0.11, 0.1]);
  assert.equal(parameters.get("/replay/publish_image"), true, "sim.yaml's override");
  assert.equal(parameters.get("/bridge/bind_port"), 0, "the bridges' own");
  const one = await getParameters(client, ["/motion/min_rate_hz"], "one");
  assert.deepEqual(one, { op: "parameterValues", id: "one", parameters: [{ name: "/motion/min_rate_hz", value: 10 }] });
  console.log(`getParameters: ${parameters.size} parameters of ${new Set([...parameters.keys()].map((n) => n.split("/")[1])).size} components`);

  // The bridges are on /diagnostics like every component (their runtime's heartbeat).
  const health = new Set();
  await r.subscribeDecoded(client, "/diagnostics", (m) => m.status.forEach((s) => health.add(s.name)));
  await r.waitFor("the bridges' heartbeats", () => health.has("bridge") && health.has("cognition"), 30000);

  const code = await robot.launch.exited;  // the dataset's end ends the run
  assert.equal(code, 0, `conbe-launch exited ${code} (log: ${robot.launch.log})`);
  // The robot is gone: its channels are unadvertised.
  await r.waitFor("channels unadvertised", () => ![...client.channels.values()].some((c) => c.topic === "/conbe/emotion"), 30000);

  for (const [topic, t] of Object.entries(kTopics)) {
    const theirs = await echoes[topic].lines();
    let common = 0;
    for (const m of theirs) {
      const ours = received[topic].get(t.key(m));
      if (!ours) continue;
      assert.deepEqual(ours, m, `${topic} ${t.key(m)}: the bridge's decoded message differs from conbe-monitor's`);
      ++common;
    }
    console.log(`${topic}: ${received[topic].size} via the bridge, ${theirs.length} via conbe-monitor, ${common} compared equal`);
    assert.ok(common >= 20, `${topic}: only ${common} messages in common`);
  }
  // The whole payload is the message: schema and payload agree to the byte.
  assert.deepEqual(trailing.slice(0, 3), [], `${trailing.length} decoded messages left bytes unread`);
  // Time came from the frames: the dataset's stamps (it starts at 1 s), increasing.
  assert.ok(times.length > 10, `only ${times.length} time messages`);
  const ns = times.map((t) => BigInt(t));
  for (let i = 1; i < ns.length; ++i) assert.ok(ns[i] >= ns[i - 1], `time went back: ${ns.slice(Math.max(0, i - 3), i + 3).join(" ")}`);
  assert.ok(ns[0] >= 1000000000n && ns[ns.length - 1] < 60000000000n, `time ${ns[0]}..${ns[ns.length - 1]} is not the dataset's`);
  client.close();
  console.log("ok");
}

main().then(() => process.exit(0), (e) => { console.error(e); process.exit(1); });
