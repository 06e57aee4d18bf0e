// Opens a dmsnav replay file in headless Chromium (Debian's /usr/bin/chromium driven by
// playwright-core, which downloads no browser) and checks that it plays:
//   - no console errors, no uncaught exceptions, no request leaving file:/data:;
//   - the canvas is not blank;
//   - scrubbing the slider changes the frame and the picture; Play advances it; a layer toggles;
//   - the behavior-tree panel lists the trees' nodes, each with a status, and follows the time:
//     mid-episode the navigator's NavigateRecovery is RUNNING, and every node shows the status
//     of its last transition at or before the cursor's time;
//   - the header's seed is exactly SEED's digits (when SEED is set).
// Usage: node replay_test.mjs REPLAY.html   (CHROMIUM=/path overrides the browser;
// SCREENSHOT=file.png saves the page after scrubbing; SEED=digits the episode's seed)
import { chromium } from "playwright-core";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { pathToFileURL } from "node:url";

const file = process.argv[2];
if (!file || !fs.existsSync(file)) {
  console.error("usage: node replay_test.mjs REPLAY.html (file not found: " + file + ")");
  process.exit(2);
}
const failures = [];
const check = (ok, what) => {
  console.log((ok ? "ok   " : "FAIL ") + what);
  if (!ok) failures.push(what);
};

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "dmsnav-chromium-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  viewport: { width: 1400, height: 1000 },
});
try {
  const page = context.pages()[0] || (await context.newPage());
  const errors = [];
  const requests = [];
  page.on("console", msg => { if (msg.type() === "error") errors.push("console: " + msg.text()); });
  page.on("pageerror", err => errors.push("exception: " + err.message));
  page.on("request", req => {
    const url = req.url();
    if (!url.startsWith("file:") && !url.startsWith("data:")) requests.push(url);
  });

  await page.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.dmsnavReplay !== undefined, null, { timeout: 15000 });
  const count = await page.evaluate(() => window.dmsnavReplay.count);
  check(count > 1, `the replay has frames (${count})`);

  // The decoded data is where the episode was: the robot starts at the scenario's start pose
  // (START=x,y, default dynamic_world's 1.0,2.5) and every LIDAR point lies in the map.
  const start = (process.env.START || "1.0,2.5").split(",").map(Number);
  const robot0 = await page.evaluate(() => window.dmsnavReplay.robot(0));
  check(Math.hypot(robot0[0] - start[0], robot0[1] - start[1]) < 0.05,
        `the robot starts at the start pose (${robot0.slice(0, 2).join(", ")})`);
  // The std system localizes with AMCL: once it has published, the estimated pose is drawn and
  // lies near the true one in a converged episode.
  const est = await page.evaluate(() => {
    const r = window.dmsnavReplay;
    let frames = 0, worst = 0;
    for (let i = 0; i < r.count; i++) {
      const e = r.estimate(i), t = r.robot(i);
      if (!e) continue;
      frames++;
      worst = Math.max(worst, Math.hypot(e[0] - t[0], e[1] - t[1]));
    }
    return [frames, worst];
  });
  check(est[0] > 0 && est[1] < 1.0,
        `the estimated pose is recorded (${est[0]} frames, worst error ${est[1].toFixed(2)} m)`);
  const scanOk = await page.evaluate(() => {
    const r = window.dmsnavReplay, b = r.bounds;
    let points = 0, outside = 0;
    for (let i = 0; i < r.count; i++) {
      for (const p of r.scan(i)) {
        points++;
        if (p[0] < b[0] - 0.2 || p[0] > b[2] + 0.2 || p[1] < b[1] - 0.2 || p[1] > b[3] + 0.2) outside++;
      }
    }
    return { points, outside };
  });
  check(scanOk.points > 0 && scanOk.outside === 0,
        `LIDAR points decode inside the map (${scanOk.points} points, ${scanOk.outside} outside)`);

  const picture = () => page.evaluate(() => document.getElementById("view").toDataURL());
  const inked = await page.evaluate(() => {
    const canvas = document.getElementById("view");
    const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
    let dark = 0;
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] + data[i + 1] + data[i + 2] < 600) dark++;
      if (i % 64 === 0) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    }
    return { dark, colours: colours.size, pixels: data.length / 4 };
  });
  check(inked.dark > 100 && inked.colours > 3,
        `the canvas is not blank (${inked.dark} of ${inked.pixels} pixels drawn, ${inked.colours} colours)`);

  // Scrub with the mouse: click the slider near its right end.
  const before = await picture();
  const frameBefore = await page.evaluate(() => window.dmsnavReplay.frame());
  const slider = await page.locator("#scrub").boundingBox();
  await page.mouse.click(slider.x + slider.width * 0.8, slider.y + slider.height / 2);
  const frameAfter = await page.evaluate(() => window.dmsnavReplay.frame());
  const after = await picture();
  check(frameAfter > frameBefore, `scrubbing moves the frame (${frameBefore} -> ${frameAfter})`);
  check(after !== before, "scrubbing changes the picture");

  if (process.env.SCREENSHOT) await page.screenshot({ path: process.env.SCREENSHOT, fullPage: true });

  // The tree panel at a time t mid-episode: every node has a row with a status badge, and the
  // status is the one its last transition up to t (read back from the timeline rows) gave it.
  await page.evaluate(() => window.dmsnavReplay.seek(Math.floor(window.dmsnavReplay.count / 2)));
  const panel = await page.evaluate(() => {
    const t = window.dmsnavReplay.time();
    const nodes = [...document.querySelectorAll("#bt tr.bt-node")].map(tr => {
      const cell = tr.querySelector("td.bt-status");
      return { tree: tr.dataset.tree, name: tr.querySelector("td.bt-name").firstChild.textContent,
               path: tr.querySelector("td.bt-name").title, status: cell.textContent,
               badge: cell.className };
    });
    // Timeline rows read "tree: path FROM -> TO"; the last one at or before t sets the status.
    const expected = new Map();
    for (const tr of document.querySelectorAll("#timeline tr")) {
      const time = Number(tr.cells[0].textContent), text = tr.cells[1].textContent;
      const m = /^(\w+): (.*) (\w+) \u2192 (\w+)$/.exec(text);
      if (m && time <= t + 0.005) expected.set(m[1] + "|" + m[2], m[4]);
    }
    return { t, nodes, expected: [...expected.entries()] };
  });
  const statuses = new Set(["IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"]);
  check(panel.nodes.length > 10 && panel.nodes.every(n => statuses.has(n.status) &&
                                                          n.badge.includes("st-" + n.status)),
        `the tree panel lists ${panel.nodes.length} nodes at t = ${panel.t.toFixed(2)} s, each with a status badge`);
  const recovery = panel.nodes.find(n => n.tree === "navigator" && n.name === "NavigateRecovery");
  check(recovery && recovery.status === "RUNNING",
        `mid-episode the navigator's NavigateRecovery is RUNNING (${recovery ? recovery.status : "missing"})`);
  const shown = new Map(panel.nodes.map(n => [n.tree + "|" + n.path, n.status]));
  const wrong = panel.expected.filter(([key, status]) => shown.get(key) !== status);
  check(panel.expected.length > 0 && wrong.length === 0,
        `the panel shows each node's last transition up to t (${panel.expected.length} nodes moved` +
        (wrong.length ? `; wrong: ${wrong.slice(0, 3).map(w => w.join(" ")).join(", ")}` : "") + ")");
  const active = panel.nodes.filter(n => n.status !== "IDLE").length;
  check(active > 0, `some nodes are not IDLE at t (${active})`);

  if (process.env.SEED) {
    const seed = await page.evaluate(() => document.getElementById("info-seed").textContent);
    check(seed === process.env.SEED, `the header shows the seed's exact digits (${seed})`);
  }

  // Play from the start for a moment.
  await page.evaluate(() => window.dmsnavReplay.seek(0));
  await page.click("#play");
  await page.waitForTimeout(700);
  await page.click("#play");
  const played = await page.evaluate(() => window.dmsnavReplay.frame());
  check(played > 0, `Play advances the frame (to ${played})`);

  // A layer checkbox redraws without it.
  const withScan = await picture();
  await page.click('input[data-layer="footprint"]');
  check((await picture()) !== withScan, "toggling a layer changes the picture");

  check(errors.length === 0, "no console errors" + (errors.length ? ": " + errors.join("; ") : ""));
  check(requests.length === 0, "no network requests" + (requests.length ? ": " + requests.join(", ") : ""));
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
if (failures.length) {
  console.log(`browser test: ${failures.length} failed`);
  process.exit(1);
}
console.log("browser test: all checks passed");
