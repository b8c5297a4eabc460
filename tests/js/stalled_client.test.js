// A client that stops reading (its socket paused) while subscribed to every channel, images
// included, beside one that reads: the reading client still gets every EmotionState frame that
// conbe-monitor echo gets, the robot's run ends normally, and the stalled client, once it reads
// again, is told how many messages it lost (status "dropped"). The bridge runs with small queues so
// the stall fills them within the run: 64 messages, 2 s of the reader's one channel, as with 16 a
// reader starved for half a second on a loaded machine lost 11 of 600 frames of its own.
// Run by ctest: with_test_domain node stalled_client.test.js BIN_DIR SOURCE_DIR BUILD_DIR
"use strict";
const assert = require("node:assert/strict");
const r = require("./robot_run.js");

async function main() {
  const dir = r.tmpDir("bridge-stalled");
  const monitor = r.echo(dir, "emotion");
  const own = await r.startBridge(dir, ["queue_messages:=64", "socket_buffer_bytes:=4096"]);
  const reader = r.connect(own.port);
  const stalled = r.connect(own.port);
  await Promise.all([reader.opened, stalled.opened]);
  const robot = await r.startRobot(dir);

  const seqs = new Set();
  await r.subscribeDecoded(reader, "/conbe/emotion", (m) => seqs.add(Number(m.frame.seq)));
  // The stalled one: every channel there is once the replay runs (the cameras' features are its).
  await r.waitFor("features advertised", () => [...stalled.channels.values()].some((c) => c.topic === "/conbe/features/hand"));
  let stalledMessages = 0;
  stalled.on("message", () => ++stalledMessages);
  for (const c of stalled.channels.values()) stalled.subscribe(c.id);
  const socket = stalled.ws._socket;  // the TCP socket under ws
  await r.sleep(200);
  socket.pause();  // stops reading: the kernel's buffers fill, then the bridge's queue

  const code = await robot.launch.exited;
  assert.equal(code, 0, `conbe-launch exited ${code} (log: ${robot.launch.log})`);
  const theirs = new Set((await monitor.lines()).map((m) => m.frame.seq));
  // From the reading client's first frame on: its bridge subscribes to emotion only once the client
  // asks, after the robot started, and on a loaded machine replay's first frames can come before
  // that reader matched (frames 0 and 1 once, in a full run). The stall began later than any of them.
  assert.ok(seqs.size > 0, "the reading client got no emotion frame");
  const first = Math.min(...seqs);
  const missing = [...theirs].filter((s) => s >= first && !seqs.has(s));
  console.log(`reading client: ${seqs.size} emotion frames from seq ${first}; conbe-monitor: ${theirs.size}; the stalled client read ${stalledMessages} messages before it stopped`);
  assert.equal(theirs.size, 600, "the robot's emotion frames (condition 1 has 600)");
  assert.deepEqual(missing, [], "the reading client lost frames while the other one stalled");

  socket.resume();
  const report = await r.waitFor("the stalled client's drop report",
    () => stalled.statuses.find((s) => s.id === "dropped" && /(\d+) in all/.test(s.message)), 60000);
  const dropped = Number(/(\d+) in all/.exec(report.message)[1]);
  console.log(`stalled client: "${report.message}"`);
  assert.ok(dropped > 0);
  assert.equal(report.level, 1);
  assert.equal(reader.statuses.filter((s) => s.id === "dropped").length, 0, "the reading client dropped nothing");
  reader.close();
  stalled.close();
  console.log("ok");
}

main().then(() => process.exit(0), (e) => { console.error(e); process.exit(1); });
