// The ros2msg schemas conbe serves (conbe-interface show --all --json, the schema registry) read by
// Foxglove's own parser, and the ROS 2 standard types compared with ROS 2's definitions as
// @foxglove/rosmsg-msgs-common ships them (Humble). Run by ctest: node ros2msg_schemas.test.js BIN_DIR
"use strict";
const assert = require("node:assert/strict");
const { execFileSync } = require("node:child_process");
const { parse } = require("@foxglove/rosmsg");
const { ros2humble } = require("@foxglove/rosmsg-msgs-common");

const binDir = process.argv[2];
const schemas = JSON.parse(execFileSync(`${binDir}/conbe-interface`, ["show", "--all", "--json"], { encoding: "utf8" }));
const standard = ["builtin_interfaces", "std_msgs", "sensor_msgs", "diagnostic_msgs"];
const checked = [];

for (const [rosName, schema] of Object.entries(schemas)) {
  assert.equal(schema.encoding, "ros2msg", rosName);
  // The whole text parses: the root first, then one definition per used type.
  const definitions = parse(schema.text, { ros2: true });
  assert.ok(definitions.length >= 1, rosName);
  for (const d of definitions.slice(1)) assert.ok(schemas[d.name.replace("/", "/msg/")], `${rosName} uses ${d.name}, which conbe does not define`);
  const [pkg, , name] = rosName.split("/");
  if (!standard.includes(pkg)) continue;
  const theirs = ros2humble[`${pkg}/${name}`];
  assert.ok(theirs, `${rosName} is not a ROS 2 Humble message`);
  // The comments are ours; the definitions (fields, types, arrays, bounds, constants) must be ROS 2's.
  const plain = (x) => JSON.parse(JSON.stringify(x));  // the parser sets absent attributes to undefined
  assert.deepEqual(plain(definitions[0].definitions), plain(theirs.definitions), `${rosName} differs from ROS 2's definition`);
  checked.push(rosName);
}
assert.deepEqual(checked.sort(), [
  "builtin_interfaces/msg/Time", "diagnostic_msgs/msg/DiagnosticArray", "diagnostic_msgs/msg/DiagnosticStatus",
  "diagnostic_msgs/msg/KeyValue", "sensor_msgs/msg/Image", "sensor_msgs/msg/JointState", "std_msgs/msg/Header"]);
console.log(`ok: ${Object.keys(schemas).length} schemas parse; ${checked.length} standard types equal ROS 2's`);
