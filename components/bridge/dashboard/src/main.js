// conbe's dashboard, the thesis's Main GUI in a browser: what conbe-bridge forwards, decoded here.
// Messages only update state; drawing happens at most `kFps` times a second, so a 10x replay is
// decimated and the page never falls behind.
import uPlot from "uplot";
import { Connection } from "./connection.js";
import { ArmView } from "./arm.js";
import { drawImage } from "./image.js";
import { SomMapView } from "./som_map.js";

const kEmotions = ["Neutral", "Hope", "Happiness", "Sadness", "Fear", "Disgust"];
const kBehaviors = ["LookAroundGreen", "InterestGreen", "ApproachGreen", "CatchGreen", "InterestFlesh",
  "LookAroundBlue", "AlertBlue", "AvoidBlue", "AlertFlesh"];
const kPhases = ["idle", "rising", "falling"];
const kWindowS = 30;
const kFps = 10;
const kPalette = ["#888", "#6a6", "#eb3", "#58c", "#a5c", "#b73", "#3aa", "#c55", "#777"];

const $ = (id) => document.getElementById(id);
const stampS = (frame) => frame.header.stamp.sec + frame.header.stamp.nanosec * 1e-9;

const state = {
  series: { t: [], dopamine: [], motivation: [] },
  emotions: [], behaviors: [],  // { t, index } for the timelines
  emotion: null, behavior: null, dopamine: null, motivation: null,
  targets: {}, states: {}, servos: null, health: new Map(), images: new Map(),
  maps: { behavior: null, emotion: null }, factors: null,
  features: { head: [], hand: [] },  // the newest few of each camera, to pair an image with its frame's blobs
  // A camera image drawn before its frame's features came (they queue behind older ones on a page
  // that fell behind, while images are latest-only): drawn again with its blobs once they are here.
  awaitingFeatures: new Map(),
  blobsDrawn: { head: null, hand: null, total: { head: 0, hand: 0 } },
  statuses: [],  // the bridge's status messages to this page (drops, errors), the newest 20
  links: null,  // conbe-motion's link_lengths_m (getParameters)
  frame: null, timeNs: null, dirty: true,
};
const kFeaturesKept = 30;
const kLinkParameter = "/motion/link_lengths_m";

function trim(list, now, key = "t") {
  while (list.length && list[0][key] < now - kWindowS) list.shift();
}

const handlers = {
  "/conbe/dopamine": (m) => {
    const t = stampS(m.frame);
    const s = state.series;
    // A replay started again: its time went back.
    if (s.t.length && t < s.t[s.t.length - 1] - 1) for (const k of Object.keys(s)) s[k].length = 0;
    s.t.push(t); s.dopamine.push(m.total); s.motivation.push(state.motivation ? state.motivation.value : null);
    while (s.t.length && s.t[0] < t - kWindowS) for (const k of Object.keys(s)) s[k].shift();
    state.dopamine = m;
    state.frame = m.frame.seq;
  },
  "/conbe/motivation": (m) => {
    state.motivation = m;
    // Same frame as the newest dopamine: fill its motivation in.
    const s = state.series;
    if (state.dopamine && state.dopamine.frame.seq === m.frame.seq && s.t.length) s.motivation[s.t.length - 1] = m.value;
  },
  "/conbe/emotion": (m) => {
    state.emotion = m;
    const t = stampS(m.frame);
    state.emotions.push({ t, index: m.expressed });
    trim(state.emotions, t);
  },
  "/conbe/behavior": (m) => {
    state.behavior = m;
    const t = stampS(m.frame);
    state.behaviors.push({ t, index: m.selected });
    trim(state.behaviors, t);
  },
  "/diagnostics": (m) => m.status.forEach((s) => state.health.set(s.name, s)),
  "/conbe/behavior/map": (m) => (state.maps.behavior = m),
  "/conbe/emotion/map": (m) => (state.maps.emotion = m),
};

// The high-rate topics whose newest message is all a frame shows: kept undecoded (a function that
// decodes), decoded when drawn, at most kFps times a second, so a 10x replay costs no more than 1x.
const latest = {
  "/conbe/joint_targets/arm": (m) => m.name.forEach((n, i) => (state.targets[n] = m.position_rad[i])),
  "/conbe/joint_targets/head": (m) => m.name.forEach((n, i) => (state.targets[n] = m.position_rad[i])),
  "/conbe/joint_states": (m) => m.name.forEach((n, i) => (state.states[n] = m.position[i])),
  "/conbe/servo_states": (m) => (state.servos = m),
  "/conbe/factors": (m) => (state.factors = m),
};
const pendingLatest = new Map();  // topic -> decode()

const kFeaturesTopics = { "/conbe/features/hand": "hand", "/conbe/features/head": "head" };

/// The features of the frame an image shows (the log time of a Features message is its frame
/// stamp), decoded; else none: blobs of another frame would lie.
function featuresOf(topic, image) {
  const list = state.features[topic.split("/").pop()];
  if (!list) return null;
  const stampNs = BigInt(image.header.stamp.sec) * 1000000000n + BigInt(image.header.stamp.nanosec);
  return list.find((f) => f.logTime === stampNs)?.decode() ?? null;
}

// One message per frame whose every message the page would use if it had the time (the plot's
// points, the timelines' entries), but whose newest is enough when it has not: decimated by the
// bridge when the page falls behind (latest-only), decoded as they come.
const kPerFrame = new Set(["/conbe/dopamine", "/conbe/motivation", "/conbe/emotion", "/conbe/behavior"]);

function wants(topic, schemaName) {
  // Decoded only when drawn (at most kFps times a second): images, the newest-only topics, features.
  // Images, the newest-only and the per-frame topics are decimated by the bridge when this page falls
  // behind (latest-only subscriptions: only their newest message waits there), so at 10x the page
  // shows the newest state instead of a backlog, and its queue there never overflows with them.
  // Features stay whole (an image is paired with the features of its own frame), and so do
  // /diagnostics (each message is one component's) and the latched maps.
  if (schemaName === "sensor_msgs/msg/Image" || topic in latest) return "latest";
  if (topic in kFeaturesTopics) return "lazy";
  if (kPerFrame.has(topic)) return "decimated";
  return topic in handlers;
}

function onMessage(topic, message, logTime, schemaName) {
  if (schemaName === "sensor_msgs/msg/Image") state.images.set(topic, message);
  else if (topic in latest) pendingLatest.set(topic, message);
  else if (topic in kFeaturesTopics) {
    const list = state.features[kFeaturesTopics[topic]];
    list.push({ logTime, decode: message });
    if (list.length > kFeaturesKept) list.shift();
  } else handlers[topic]?.(message);
  state.dirty = true;
}

// ---- drawing --------------------------------------------------------------------------------------

const plot = new uPlot({
  width: Math.max(400, $("plot-dopamine").clientWidth || 800), height: 220,
  scales: { x: { time: false } },
  axes: [{ label: "frame time, s" }, { label: "dopamine / motivation" }],
  series: [{ label: "t" }, { label: "dopamine (total)", stroke: "#c44", width: 1.5 }, { label: "motivation", stroke: "#36b", width: 1.5 }],
}, [[], [], []], $("plot-dopamine"));

function bars(el, names, probabilities, active) {
  if (el.children.length !== names.length) {
    el.innerHTML = names.map((n) => `<div class="bar"><span>${n}</span><div><div class="fill"></div></div><span class="p"></span></div>`).join("");
  }
  names.forEach((_, i) => {
    const row = el.children[i];
    row.classList.toggle("active", i === active);
    row.querySelector(".fill").style.width = `${(100 * probabilities[i]).toFixed(1)}%`;
    row.querySelector(".p").textContent = probabilities[i].toFixed(3);
  });
}

function timeline(canvas, entries) {
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (!entries.length) return;
  const end = entries[entries.length - 1].t;
  const x = (t) => ((t - (end - kWindowS)) / kWindowS) * canvas.width;
  entries.forEach((e, i) => {
    const next = i + 1 < entries.length ? entries[i + 1].t : end;
    ctx.fillStyle = kPalette[e.index % kPalette.length];
    ctx.fillRect(x(e.t), 0, Math.max(1, x(next) - x(e.t)), canvas.height);
  });
}

function table(el, rows) {
  el.querySelector("tbody").innerHTML = rows.join("");
}

const arm = new ArmView($("arm"));
const maps = { behavior: new SomMapView($("behavior-map"), $("behavior-map-legend")),
  emotion: new SomMapView($("emotion-map"), $("emotion-map-legend")) };

function draw() {
  if (!state.dirty) return;
  state.dirty = false;
  for (const [topic, decode] of pendingLatest) latest[topic](decode());
  pendingLatest.clear();
  const s = state.series;
  plot.setData([s.t, s.dopamine, s.motivation]);
  if (state.timeNs !== null) $("time").textContent = (Number(state.timeNs) * 1e-9).toFixed(2);
  if (state.frame !== null) $("frame").textContent = state.frame;
  if (state.dopamine) {
    const d = state.dopamine;
    $("stimulus").textContent = `condition ${d.condition}, phase ${kPhases[d.phase] ?? d.phase}; positive ${d.positive.toFixed(3)}, ` +
      `negative ${d.negative.toFixed(3)}; omega_n ${d.omega_n.toFixed(2)} rad/s, zeta ${d.zeta.toFixed(2)}`;
  }
  if (state.emotion) {
    $("emotion-expressed").textContent = kEmotions[state.emotion.expressed] ?? state.emotion.expressed;
    bars($("emotion-bars"), kEmotions, state.emotion.probabilities, state.emotion.expressed);
  }
  if (state.behavior) {
    $("behavior-selected").textContent = kBehaviors[state.behavior.selected] ?? state.behavior.selected;
    bars($("behavior-bars"), kBehaviors, state.behavior.probabilities, state.behavior.selected);
  }
  timeline($("emotion-timeline"), state.emotions);
  timeline($("behavior-timeline"), state.behaviors);
  const joints = [...new Set([...Object.keys(state.targets), ...Object.keys(state.states)])].sort();
  const f = (v) => (v === undefined ? "-" : v.toFixed(3));
  table($("joints"), joints.map((j) => `<tr><td>${j}</td><td class="num">${f(state.targets[j])}</td><td class="num">${f(state.states[j])}</td></tr>`));
  arm.draw(state.targets, state.states, state.links);
  maps.behavior.draw(state.maps.behavior, state.factors?.behavior_bmu);
  maps.emotion.draw(state.maps.emotion, state.factors?.emotion_bmu);
  if (state.servos) {
    table($("servos"), state.servos.servos.map((v) => `<tr class="${v.error_bits || !v.responding ? "level2" : ""}"><td>${v.joint}</td><td>${v.id}</td>` +
      `<td class="num">${v.temperature_c.toFixed(1)}</td><td class="num">${v.load_ratio.toFixed(2)}</td><td class="num">${v.voltage_v.toFixed(1)}</td>` +
      `<td>0x${v.error_bits.toString(16).padStart(2, "0")}</td><td>${v.torque_enabled ? "on" : "off"}</td><td>${v.responding ? "yes" : "NO"}</td>` +
      `<td class="num">${v.timeouts}</td></tr>`));
  }
  const levels = ["OK", "WARN", "ERROR", "STALE"];
  table($("health"), [...state.health.values()].sort((a, b) => a.name.localeCompare(b.name)).map((h) =>
    `<tr class="level${h.level}"><td>${h.name}</td><td>${levels[h.level] ?? h.level}</td><td>${escape(h.message)}</td><td>${escape(h.hardware_id)}</td></tr>`));
  for (const [topic, decode] of state.images) drawCameraOrImage(topic, decode());
  state.images.clear();
  for (const [topic, image] of state.awaitingFeatures)
    if (featuresOf(topic, image)) drawCameraOrImage(topic, image);
}

/// An image; a camera's with the blobs of its own frame when that frame's features are here, else
/// alone until they come (awaitingFeatures).
function drawCameraOrImage(topic, image) {
  const camera = topic.startsWith("/conbe/image/") ? topic.split("/").pop() : null;
  const features = camera ? featuresOf(topic, image) : null;
  const drawn = drawImage($(camera ? "cameras" : "images"), topic, image, features);
  if (!camera) return;
  if (!features) {
    state.awaitingFeatures.set(topic, image);
    return;
  }
  state.awaitingFeatures.delete(topic);
  state.blobsDrawn[camera] = { seq: Number(features.frame.seq), blobs: drawn };
  state.blobsDrawn.total[camera] += drawn;
}

function escape(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

setInterval(draw, 1000 / kFps);

// ---- connection -------------------------------------------------------------------------------------

const params = new URLSearchParams(location.search);
const url = params.get("ws") ?? `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/`;
new Connection(url, {
  wants,
  onMessage,
  onTime: (ns) => { state.timeNs = ns; state.dirty = true; },
  onState: (text, ok) => { $("connection").textContent = text; $("connection").className = ok ? "ok" : "bad"; },
  onStatus: (s) => {
    $("server-status").textContent = s.level > 0 ? `bridge: ${s.message}` : "";
    state.statuses.push({ level: s.level, id: s.id, message: s.message });
    if (state.statuses.length > 20) state.statuses.shift();
  },
  parameterNames: [kLinkParameter],
  onParameters: (list) => {
    const links = list.find((p) => p.name === kLinkParameter)?.value;
    if (Array.isArray(links) && links.length === 5 && links.every((l) => Number.isFinite(l) && l > 0)) {
      state.links = links;
      state.dirty = true;
    }
  },
});

// For the browser test: what the page holds.
window.conbeDashboard = {
  plotPoints: () => state.series.t.length,
  expressed: () => (state.emotion ? kEmotions[state.emotion.expressed] : null),
  emotionSeq: () => (state.emotion ? Number(state.emotion.frame.seq) : null),
  factorsSeq: () => (state.factors ? Number(state.factors.frame.seq) : null),
  mapMarked: () => ({ behavior: maps.behavior.markedNode(), emotion: maps.emotion.markedNode() }),
  mapNodes: () => ({ behavior: state.maps.behavior?.labels.length ?? 0, emotion: state.maps.emotion?.labels.length ?? 0 }),
  blobsDrawn: () => state.blobsDrawn,
  armLinks: () => state.links,
  armPalm: () => arm.palm,
  statuses: () => state.statuses,
};
