// conbe-bridge, measured (reported, never asserted): the sim robot in real time (30 fps) on
// condition 1 and a bridge of its own with two Foxglove clients subscribed to every channel. Over
// the middle 10 s of the run: the bridge's CPU (% of one core) and memory, and the latency from the
// replay's publication of a hand-camera frame (FrameRef.source_publish_time_ns, wall clock) to its
// arrival at a client (DDS + bridge + WebSocket), p50/p99. Anchor: conbe-monitor echo features/hand
// --json over the same window (its CPU; one topic decoded to JSON). And the bridge's own latency,
// apart from DDS: from a sample's arrival in the bridge to its frame handed to the socket, as the
// bridge reports it in its /diagnostics (forward_latency_p50_us, p99, max over its newest 8192 frames).
// A second anchor, conbe-record of every topic (uncompressed): the cost of reading the whole graph.
//   build/tests/with_test_domain node tests/bench/bridge/bench_bridge.js build/bin . build [--also OTHER_BIN_DIR] [--no-images]
// --also runs a second bridge (OTHER_BIN_DIR/conbe-bridge, another build) with two clients of its own
// in the same run, so two builds are compared under the same load (the machine is shared).
// --no-images: the clients subscribe to every channel but the images (sensor_msgs/Image).
// (NODE_PATH=build/js/node_modules, after ctest -R JsTools.NpmCi)
"use strict";
const fs = require("node:fs");
const path = require("node:path");
const r = require(path.join(__dirname, "../../js/robot_run.js"));
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const ticks = (pid) => {
  const f = fs.readFileSync(`/proc/${pid}/stat`, "utf8").split(") ")[1].split(" ");
  return Number(f[11]) + Number(f[12]);  // utime + stime, clock ticks (100 Hz)
};
const rssKb = (pid) => Number(/VmRSS:\s+(\d+)/.exec(fs.readFileSync(`/proc/${pid}/status`, "utf8"))[1]);
const pct = (a, p) => a[Math.min(a.length - 1, Math.floor(p * a.length))];

/// A bridge with two clients subscribed to every channel once the robot's topics are advertised; the
/// first client decodes features/hand (latency) and /diagnostics (the bridge's own numbers).
async function benchBridge(bridge, port, noImages) {
  const clients = [r.connect(port), r.connect(port)];
  await Promise.all(clients.map((c) => c.opened));
  const b = { bridge, clients, latencies: [], messages: 0, bytes: 0, measuring: false, diagnostics: null };
  b.subscribeAll = async () => {
    await r.waitFor("features advertised", () => [...clients[0].channels.values()].some((c) => c.topic === "/conbe/features/hand"));
    await r.sleep(1000);
    b.channels = clients[0].channels.size;
    for (const [k, client] of clients.entries()) {
      for (const ch of client.channels.values()) {
        if (noImages && ch.schemaName === "sensor_msgs/msg/Image") continue;
        const decoded = k === 0 && (ch.topic === "/conbe/features/hand" || ch.topic === "/diagnostics");
        const reader = decoded ? new MessageReader(parse(ch.schema, { ros2: true })) : null;
        const id = client.subscribe(ch.id);
        client.on("message", (m) => {
          if (m.subscriptionId !== id || !b.measuring) return;
          const now = BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e6));  // wall clock, ns (~0.3 us steps)
          ++b.messages;
          b.bytes += m.data.byteLength;
          if (reader && ch.topic === "/diagnostics") {
            const d = reader.readMessage(new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength));
            for (const s of d.status) {
              const values = Object.fromEntries(s.values.map((kv) => [kv.key, kv.value]));
              if (s.name === "bridge" && Number(values.pid) === bridge.pid) b.diagnostics = values;
            }
          } else if (reader) {
            const f = reader.readMessage(new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength));
            b.latencies.push(Number(now - BigInt(f.frame.source_publish_time_ns)) / 1e6);
          }
        });
      }
    }
  };
  return b;
}

function report(name, b, wall_s, cpu, rss) {
  b.latencies.sort((x, y) => x - y);
  console.log(`  ${name}:  CPU ${cpu.toFixed(1)} % of one core, RSS ${(rss / 1024).toFixed(1)} MiB; ${b.messages} messages, ${(b.bytes / wall_s / 1024).toFixed(0)} KiB/s to the clients`);
  if (b.latencies.length)
    console.log(`    latency replay publish -> client (features/hand, ${b.latencies.length} frames): p50 ${pct(b.latencies, 0.5).toFixed(2)} ms, ` +
      `p99 ${pct(b.latencies, 0.99).toFixed(2)} ms, max ${b.latencies[b.latencies.length - 1].toFixed(2)} ms`);
  const d = b.diagnostics;
  if (d)
    console.log(`    bridge-internal (sample in -> frame to socket, its newest ${Math.min(8192, Number(d.frames_forwarded))} frames): ` +
      `p50 ${Number(d.forward_latency_p50_us).toFixed(1)} us, p99 ${Number(d.forward_latency_p99_us).toFixed(1)} us, ` +
      `max ${Number(d.forward_latency_max_us).toFixed(1)} us`);
}

async function main() {
  const also = process.argv.indexOf("--also") > 0 ? process.argv[process.argv.indexOf("--also") + 1] : null;
  const noImages = process.argv.includes("--no-images");
  const dir = r.tmpDir("bench-bridge");
  const own = await r.startBridge(dir);
  const benches = [["bridge", await benchBridge(own.bridge, own.port, noImages)]];
  if (also) {
    const other = await r.startBridge(path.join(dir, "also"), [], path.resolve(also, "conbe-bridge"));
    benches.push([`bridge of ${also}`, await benchBridge(other.bridge, other.port, noImages)]);
  }
  const monitor = r.start("conbe-monitor", ["echo", "features/hand", "--json"], path.join(dir, "echo.jsonl"));
  // The second anchor: every topic read as bytes (images too), as the bridge does, and written to an
  // uncompressed MCAP: what reading the whole graph from DDS costs without any WebSocket.
  const recorder = r.start("conbe-record", ["-o", path.join(dir, "anchor.mcap"), "compression:=none"], path.join(dir, "record.log"));
  const robot = await r.startRobot(dir);
  await Promise.all(benches.map(([, b]) => b.subscribeAll()));
  await r.sleep(3000);
  const t0 = { monitor: ticks(monitor.pid), recorder: ticks(recorder.pid), wall: performance.now(), bridges: benches.map(([, b]) => ticks(b.bridge.pid)) };
  benches.forEach(([, b]) => (b.measuring = true));
  await r.sleep(10000);
  benches.forEach(([, b]) => (b.measuring = false));
  const wall_s = (performance.now() - t0.wall) / 1000;
  const cpu = (pid, start) => (100 * (ticks(pid) - start)) / 100 / wall_s;
  const cpus = benches.map(([, b], i) => [cpu(b.bridge.pid, t0.bridges[i]), rssKb(b.bridge.pid)]);
  const monitor_cpu = cpu(monitor.pid, t0.monitor), monitor_rss = rssKb(monitor.pid);
  const recorder_cpu = cpu(recorder.pid, t0.recorder);
  const load = fs.readFileSync("/proc/loadavg", "utf8").split(" ").slice(0, 3).join(" ");
  await robot.launch.exited;
  console.log(`window ${wall_s.toFixed(1)} s; two clients per bridge on every channel (${benches[0][1].channels} channels); load average ${load}`);
  benches.forEach(([name, b], i) => report(name, b, wall_s, ...cpus[i]));
  console.log(`  anchor conbe-monitor echo features/hand --json: CPU ${monitor_cpu.toFixed(1)} %, RSS ${(monitor_rss / 1024).toFixed(1)} MiB`);
  console.log(`  anchor conbe-record (every topic as bytes, images included, uncompressed MCAP): CPU ${recorder_cpu.toFixed(1)} %`);
  benches.forEach(([, b]) => b.clients.forEach((c) => c.close()));
}

main().then(() => process.exit(0), (e) => { console.error(e); process.exit(1); });
