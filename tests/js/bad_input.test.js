// Bad input to conbe-bridge while the sim robot runs: malformed JSON, unknown ops and channel ids,
// garbage binary frames, a 100 MB frame, 200 connections at once, no subprotocol, a path outside the
// dashboard. Each gets a clear status (level 2), a closed connection or a refused handshake; the
// bridge answers a new client afterwards, and the robot's run ends normally with every frame.
// Run by ctest: with_test_domain node bad_input.test.js BIN_DIR SOURCE_DIR BUILD_DIR
"use strict";
const assert = require("node:assert/strict");
const http = require("node:http");
const WebSocket = require("ws");
const r = require("./robot_run.js");

const kProtocol = "foxglove.websocket.v1";

/// A raw WebSocket: every text message parsed, resolves once open.
function raw(port) {
  const ws = new WebSocket(`ws://127.0.0.1:${port}`, [kProtocol]);
  ws.texts = [];
  ws.on("message", (data, binary) => { if (!binary) ws.texts.push(JSON.parse(data.toString())); });
  ws.opened = new Promise((resolve, reject) => { ws.on("open", resolve); ws.on("error", reject); });
  ws.closed = new Promise((resolve) => ws.on("close", (code, reason) => resolve({ code, reason: reason.toString() })));
  return ws;
}

async function expectStatus(ws, send, pattern) {
  const before = ws.texts.length;
  ws.send(send);
  const s = await r.waitFor(`a status for ${String(send).slice(0, 40)}`,
    () => ws.texts.slice(before).find((m) => m.op === "status"), 10000);
  assert.equal(s.level, 2, s.message);
  assert.match(s.message, pattern);
}

function get(port, path) {
  return new Promise((resolve, reject) => {
    // One connection a request: websocketpp answers one HTTP request and closes.
    http.get({ host: "127.0.0.1", port, path, agent: false }, (res) => {
      let body = "";
      res.on("data", (d) => (body += d));
      res.on("end", () => resolve({ status: res.statusCode, body, type: res.headers["content-type"] }));
    }).on("error", reject);
  });
}

async function main() {
  const dir = r.tmpDir("bridge-bad-input");
  const monitor = r.echo(dir, "emotion");
  const own = await r.startBridge(dir, ["max_clients:=32"]);
  const robot = await r.startRobot(dir);
  const port = own.port;

  const ws = raw(port);
  await ws.opened;
  await r.waitFor("serverInfo and advertise", () => ws.texts.some((m) => m.op === "advertise"));
  await expectStatus(ws, "{not json", /malformed JSON/);
  await expectStatus(ws, "[]", /"op"/);
  await expectStatus(ws, JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 99999 }] }), /unknown channel id 99999/);
  await expectStatus(ws, JSON.stringify({ op: "subscribe", subscriptions: "all" }), /must be an array/);
  await expectStatus(ws, JSON.stringify({ op: "unsubscribe", subscriptionIds: [42] }), /no subscription 42/);
  await expectStatus(ws, JSON.stringify({ op: "advertise", channels: [{ id: 1, topic: "/conbe/joint_targets/arm", encoding: "cdr", schemaName: "conbe_msgs/msg/JointTargets" }] }), /client publishing is disabled/);
  await expectStatus(ws, Buffer.from([0x01, 1, 0, 0, 0, 0, 1, 0, 0]), /client publishing is disabled/);
  await expectStatus(ws, Buffer.from([0x7f, 1, 2]), /unknown binary opcode/);
  await expectStatus(ws, JSON.stringify({ op: "setParameters", parameters: [{ name: "/emotion/x", value: 1 }] }), /read-only/);
  await expectStatus(ws, JSON.stringify({ op: "fetchAsset", uri: "file:///etc/passwd", requestId: 1 }), /unsupported op/);
  // getParameters: the bridge's own declared parameters.
  ws.send(JSON.stringify({ op: "getParameters", parameterNames: [], id: "p" }));
  const values = await r.waitFor("parameterValues", () => ws.texts.find((m) => m.op === "parameterValues"), 10000);
  assert.equal(values.id, "p");
  assert.ok(values.parameters.some((p) => p.name === "/bridge/client_publish" && p.value === false), JSON.stringify(values));

  // A 100 MB frame: closed with 1009 (message too big), not read into memory.
  const big = raw(port);
  await big.opened;
  big.send(Buffer.alloc(100 * 1024 * 1024));
  const closedBig = await big.closed;
  console.log(`100 MB frame: closed with ${closedBig.code} "${closedBig.reason}"`);
  assert.ok(closedBig.code === 1009 || closedBig.code === 1006, `closed with ${closedBig.code}`);

  // 200 connections at once: at most max_clients open (the first one included), the rest refused.
  const many = Array.from({ length: 200 }, () => raw(port));
  const outcomes = await Promise.all(many.map((c) => c.opened.then(() => "open", () => "refused")));
  const opened = outcomes.filter((o) => o === "open").length;
  console.log(`200 connections: ${opened} open, ${200 - opened} refused`);
  assert.ok(opened >= 1 && opened <= 31, `${opened} opened`);
  assert.equal(outcomes.length, 200);
  many.forEach((c) => c.terminate());

  // No subprotocol: refused at the handshake.
  const plain = new WebSocket(`ws://127.0.0.1:${port}`);
  const refused = await new Promise((resolve) => { plain.on("open", () => resolve(false)); plain.on("error", () => resolve(true)); });
  assert.ok(refused, "a client without the foxglove.websocket.v1 subprotocol was accepted");

  // HTTP: the dashboard's page, nothing outside its folder.
  const index = await get(port, "/");
  assert.equal(index.status, 200);
  assert.match(index.type, /text\/html/);
  assert.match(index.body, /app\.js/);
  for (const path of ["/../CMakeCache.txt", "/%2e%2e/CMakeCache.txt", "/.hidden", "/sub/dir.js", "/nothing.js"])
    assert.equal((await get(port, path)).status, 404, path);

  // Still serving: a new client gets serverInfo and the robot's channels.
  await r.sleep(500);
  const after = raw(port);
  await after.opened;
  await r.waitFor("a new client's advertise", () => after.texts.some((m) => m.op === "advertise" && m.channels.some((c) => c.topic === "/conbe/emotion")), 10000);
  after.close();
  ws.close();

  const code = await robot.launch.exited;
  assert.equal(code, 0, `conbe-launch exited ${code} (log: ${robot.launch.log})`);
  assert.equal((await monitor.lines()).length, 600, "the robot's emotion frames (condition 1 has 600)");
  assert.equal(own.bridge.exitCode, null, "the bridge is still running");
  console.log("ok");
}

main().then(() => process.exit(0), (e) => { console.error(e); process.exit(1); });
