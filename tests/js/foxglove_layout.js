// What bringup/foxglove/conbe.json (the Foxglove layout) refers to: each panel of the layout tree
// with its config, and every topic (and first message field) a panel names, so a test can check
// them against what the robot advertises. Foxglove message paths are "/topic.field[index].field".
"use strict";
const fs = require("node:fs");

/// The panel ids the layout tree places ("first"/"second" splits down to panel ids).
function placedPanels(node) {
  if (typeof node === "string") return [node];
  return [...placedPanels(node.first), ...placedPanels(node.second)];
}

/// "/conbe/emotion.probabilities[0]" -> { topic: "/conbe/emotion", field: "probabilities" }
function splitPath(path) {
  const dot = path.indexOf(".");
  if (dot < 0) return { topic: path, field: null };
  return { topic: path.slice(0, dot), field: path.slice(dot + 1).split(/[.[]/)[0] };
}

/// Every { panel, topic, field } the layout's panels name.
function layoutReferences(file) {
  const layout = JSON.parse(fs.readFileSync(file, "utf8"));
  const refs = [];
  for (const [panel, config] of Object.entries(layout.configById)) {
    for (const p of config.paths ?? []) refs.push({ panel, ...splitPath(p.value) });
    if (config.imageMode?.imageTopic) refs.push({ panel, topic: config.imageMode.imageTopic, field: null });
    if (config.topicPath) refs.push({ panel, ...splitPath(config.topicPath) });
    if (config.topicToRender) refs.push({ panel, topic: config.topicToRender, field: null });
  }
  return { panels: placedPanels(layout.layout), configured: Object.keys(layout.configById), refs };
}

module.exports = { layoutReferences };
