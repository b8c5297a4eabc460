// A foxglove.websocket.v1 client for the browser (docs/spec.md of foxglove/ws-protocol): connects to
// the bridge that served the page, subscribes to the wanted topics as they are advertised, decodes
// each message's CDR with its advertised ros2msg schema, and reconnects by itself.
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

export class Connection {
  /// wants(topic, schemaName): false, true (decode each message), "lazy" (onMessage gets a function
  /// that decodes: decoded only when drawn), "decimated" (decoded, and subscribed latest-only: the
  /// bridge keeps only the newest message of it waiting for this page, so a page slower than the robot
  /// gets the newest state, not a backlog) or "latest" (both lazy and latest-only);
  /// onMessage(topic, message, logTimeNs, schemaName);
  /// onState(text, ok)
  /// onParameters(list of { name, value }): the answer to getParameters, asked on every connection
  /// for `parameterNames`.
  constructor(url, { wants, onMessage, onTime, onState, onStatus, parameterNames = [], onParameters = () => {} }) {
    Object.assign(this, { url, wants, onMessage, onTime, onState, onStatus, parameterNames, onParameters });
    this.retryMs = 500;
    this.connect();
  }

  connect() {
    this.channels = new Map();       // channel id -> { topic, reader }
    this.subscriptions = new Map();  // subscription id -> channel id
    this.nextSubscription = 1;
    const ws = new WebSocket(this.url, ["foxglove.websocket.v1"]);
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    ws.onopen = () => {
      this.retryMs = 500;
      this.onState("connected", true);
      if (this.parameterNames.length) this.askParameters();
    };
    ws.onclose = () => {
      this.onState(`disconnected, retrying in ${(this.retryMs / 1000).toFixed(1)} s`, false);
      setTimeout(() => this.connect(), this.retryMs);
      this.retryMs = Math.min(this.retryMs * 2, 5000);
    };
    ws.onmessage = (event) => (typeof event.data === "string" ? this.text(JSON.parse(event.data)) : this.binary(event.data));
  }

  text(msg) {
    if (msg.op === "advertise") {
      const subscribe = [];
      for (const c of msg.channels) {
        const want = c.encoding === "cdr" && c.schemaEncoding === "ros2msg" && this.wants(c.topic, c.schemaName);
        if (!want) continue;
        this.channels.set(c.id, { topic: c.topic, schemaName: c.schemaName, lazy: want === "lazy" || want === "latest",
          reader: new MessageReader(parse(c.schema, { ros2: true })) });
        const id = this.nextSubscription++;
        this.subscriptions.set(id, c.id);
        const latestOnly = want === "latest" || want === "decimated";
        subscribe.push(latestOnly ? { id, channelId: c.id, latestOnly } : { id, channelId: c.id });
      }
      if (subscribe.length) this.ws.send(JSON.stringify({ op: "subscribe", subscriptions: subscribe }));
    } else if (msg.op === "unadvertise") {
      for (const id of msg.channelIds) this.channels.delete(id);
      for (const [sub, ch] of this.subscriptions) if (!this.channels.has(ch)) this.subscriptions.delete(sub);
    } else if (msg.op === "status") {
      this.onStatus(msg);
    } else if (msg.op === "parameterValues" && msg.id === "dashboard") {
      this.onParameters(msg.parameters);
      // A component that starts after the page asks again until it has answered.
      const missing = this.parameterNames.filter((n) => !msg.parameters.some((p) => p.name === n));
      if (missing.length) setTimeout(() => this.askParameters(), 1000);
    }
  }

  askParameters() {
    if (this.ws.readyState === WebSocket.OPEN)
      this.ws.send(JSON.stringify({ op: "getParameters", parameterNames: this.parameterNames, id: "dashboard" }));
  }

  binary(buffer) {
    const view = new DataView(buffer);
    const op = view.getUint8(0);
    if (op === 0x02) {
      this.onTime(view.getBigUint64(1, true));
    } else if (op === 0x01) {
      const channel = this.channels.get(this.subscriptions.get(view.getUint32(1, true)));
      if (!channel) return;  // unsubscribed meanwhile
      const logTime = view.getBigUint64(5, true);
      const bytes = new Uint8Array(buffer, 13);
      const message = channel.lazy ? () => channel.reader.readMessage(bytes) : channel.reader.readMessage(bytes);
      this.onMessage(channel.topic, message, logTime, channel.schemaName);
    }
  }
}
