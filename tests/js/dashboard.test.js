// The dashboard conbe-bridge serves (http://HOST:PORT/) in a real headless Chromium (Debian's
// chromium, driven by npm puppeteer-core), beside the sim robot on condition 1: the page loads with
// no console error, shows the expressed emotion the robot published last (as conbe-monitor echo saw
// it), and its dopamine/motivation plot holds points. A screenshot goes to the test log's folder.
// Run by ctest: with_test_domain node dashboard.test.js BIN_DIR SOURCE_DIR BUILD_DIR
"use strict";
const assert = require("node:assert/strict");
const fs = require("node:fs");
const path = require("node:path");
const puppeteer = require("puppeteer-core");
const r = require("./robot_run.js");

const kEmotions = ["Neutral", "Hope", "Happiness", "Sadness", "Fear", "Disgust"];  // classes.hpp

async function main() {
  const dir = r.tmpDir("bridge-dashboard");
  const monitor = r.echo(dir, "emotion");
  const own = await r.startBridge(dir);
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", `--user-data-dir=${path.join(dir, "chromium")}`],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 1100 });
    const errors = [];
    page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
    page.on("pageerror", (e) => errors.push(`page: ${e.message}`));
    page.on("requestfailed", (q) => errors.push(`request failed: ${q.url()}`));
    const response = await page.goto(`http://127.0.0.1:${own.port}/`, { waitUntil: "load" });
    assert.equal(response.status(), 200);

    const robot = await r.startRobot(dir);
    await page.waitForFunction(() => window.conbeDashboard && window.conbeDashboard.plotPoints() > 30, { timeout: 120000 });
    const code = await robot.launch.exited;
    assert.equal(code, 0, `conbe-launch exited ${code} (log: ${robot.launch.log})`);

    const theirs = await monitor.lines();
    const last = theirs[theirs.length - 1];
    // The page shows the last frame's emotion once it has it (the dashboard draws at 10 Hz).
    await page.waitForFunction((seq) => window.conbeDashboard.emotionSeq() === seq, { timeout: 30000 }, last.frame.seq)
      .catch(async (e) => {
        throw new Error(`the page's last emotion is frame ${await page.evaluate(() => window.conbeDashboard.emotionSeq())}, ` +
          `conbe-monitor's ${last.frame.seq} (${e.message}); errors: ${errors.join("; ")}`);
      });
    await r.sleep(300);
    const shown = await page.$eval("#emotion-expressed", (e) => e.textContent);
    assert.equal(shown, kEmotions[last.expressed], `the page shows ${shown}, the robot expressed ${kEmotions[last.expressed]} last`);
    const points = await page.evaluate(() => window.conbeDashboard.plotPoints());
    assert.ok(points > 30, `the plot holds ${points} points`);
    assert.ok(await page.$("#plot-dopamine canvas"), "uPlot drew its canvas");
    const health = await page.$$eval("#health tbody tr", (rows) => rows.length);
    assert.ok(health >= 1, "the health table lists components");
    const connection = await page.$eval("#connection", (e) => e.textContent);
    assert.equal(connection, "connected");

    const shot = path.join(r.buildDir, "test-artifacts", "dashboard.png");
    fs.mkdirSync(path.dirname(shot), { recursive: true });
    await page.screenshot({ path: shot, fullPage: true });
    console.log(`expressed ${shown} (frame ${last.frame.seq}), ${points} plot points, ${health} components; screenshot ${shot}`);
    assert.deepEqual(errors, [], "the page logged errors");
  } finally {
    await browser.close();
  }
  console.log("ok");
}

main().then(() => process.exit(0), (e) => { console.error(e); process.exit(1); });
