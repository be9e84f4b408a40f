// Browser tests of `rbcx serve` (ctest: test_serve_browser). Starts the server on a free port,
// drives its page in Debian's headless chromium through Playwright (playwright-core, no browser
// download), and checks what the issue asks of the live session:
//   a frame arrives and the cell's red is in the canvas; dragging the G slider changes the
//   solver's G and the caption; toggling an effect removes its stage; orbiting changes the
//   picture and not the physics; no token -> 403; garbage messages leave the session running;
//   a second viewer and a closed tab; SIGTERM writes the results whole.
// usage: node serve_test.mjs RBCX SCENE OUT_DIR   (screenshots go to OUT_DIR for a person)
import { chromium } from "playwright-core";
import { spawn, spawnSync } from "node:child_process";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";

const [rbcx, scene, outDir] = process.argv.slice(2);
if (!rbcx || !scene || !outDir) {
  console.error("usage: node serve_test.mjs RBCX SCENE OUT_DIR");
  process.exit(2);
}
fs.rmSync(outDir, { recursive: true, force: true });
fs.mkdirSync(outDir, { recursive: true });
const chromiumPath = process.env.RBCX_CHROMIUM || "/usr/bin/chromium";

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// Polls `f` until it returns a truthy value (returned) or `ms` pass (throws with `what`).
async function until(what, f, ms = 30000) {
  const t0 = Date.now();
  for (;;) {
    const v = await f();
    if (v) return v;
    if (Date.now() - t0 > ms) throw new Error(`timed out waiting for ${what}`);
    await sleep(100);
  }
}

// The server, with the scene at a small mesh so it moves at a live pace on 2 cores.
const server = spawn(rbcx, ["serve", scene, "--set", "cell.mesh_level=3", "--port", "0", "--out",
                            path.join(outDir, "session"), "--threads", "1"],
                     { stdio: ["ignore", "pipe", "pipe"] });
let serverOut = "", serverErr = "";
server.stdout.on("data", (d) => (serverOut += d));
server.stderr.on("data", (d) => (serverErr += d));
let exitCode = null;
const exited = new Promise((r) => server.on("exit", (code, sig) => { exitCode = code ?? sig; r(); }));
let browser = null;

async function main() {
  const url = await until("the URL", () => (serverOut.match(/open (http\S+)/) || [])[1], 60000);
  const base = url.split("?")[0];
  const token = new URL(url).searchParams.get("token");
  assert.match(token, /^[0-9a-f]{32}$/, "a 128-bit random token");
  const status = async () => (await fetch(`${base}status?token=${token}`)).json();

  // Without the token, or with a wrong one: 403, and nothing runs.
  assert.equal((await fetch(base)).status, 403);
  assert.equal((await fetch(`${base}status`)).status, 403);
  assert.equal((await fetch(`${base}status?token=${"0".repeat(32)}`)).status, 403);
  assert.equal((await fetch(`${base}ws`)).status, 403);
  let s = await status();
  assert.equal(s.paused, true, "starts paused");
  assert.equal(s.t_star, 0, "at t* = 0");
  console.log("ok: 403 without the token; paused at t* = 0");

  browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync"],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  page.on("console", (m) => { if (m.type() === "error") console.log("page:", m.text()); });
  // A WebSocket without the token is refused too.
  await page.goto(`${base}?token=${token}`);
  const wsRefused = await page.evaluate((b) => new Promise((res) => {
    const w = new WebSocket(b.replace("http", "ws") + "ws");
    w.onopen = () => res(false);
    w.onclose = () => res(true);
  }), base);
  assert.equal(wsRefused, true, "a WebSocket without the token is closed before it opens");

  // A frame arrives, and the cell's red is in it.
  await page.waitForFunction(() => window.rbcx.frames >= 1, null, { timeout: 30000 });
  const box = await page.locator("#view").boundingBox();
  assert.ok(Math.abs(box.width - 1280) < 1 && Math.abs(box.height - 720) < 1, "the canvas is shown at frame size");
  const red = await page.evaluate(() => {
    const c = document.getElementById("view");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 110 && d[i] > 1.6 * d[i + 1] && d[i] > 1.6 * d[i + 2]) n++;
    return n;
  });
  assert.ok(red > 3000, `the membrane's red fills part of the picture (${red} pixels)`);
  await page.screenshot({ path: path.join(outDir, "1_first_frame.png") });
  console.log(`ok: first frame, ${red} red pixels`);

  const canvasHash = () => page.evaluate(async () => {
    const c = document.getElementById("view");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 7) h = Math.imul(h ^ d[i], 16777619) >>> 0;
    return h;
  });
  const region = (x0, y0, x1, y1) => page.evaluate(([a, b, c, e]) => {
    const cv = document.getElementById("view");
    return Array.from(cv.getContext("2d").getImageData(a, b, c - a, e - b).data.filter((_, i) => i % 4 === 0)).join(",");
  }, [x0, y0, x1, y1]);
  const framesNow = () => page.evaluate(() => window.rbcx.frames);
  const widget = (name) => s.panel.widgets[name];
  const at = (x, y) => [box.x + x, box.y + y];

  // Drag the G slider (logarithmic, 1e-4 to 10) from the middle of its frame (G ~ 0.03) to 80%
  // (G ~ 1.5; ImGui's track is the frame less its padding and grab, so not exactly 1).
  s = await status();
  const captionBefore = await region(0, 0, 700, 40);
  const g = widget("G");
  const y = (g[1] + g[3]) / 2;
  const x = (f) => g[0] + f * (g[2] - g[0]);
  await page.mouse.move(...at(x(0.5), y));
  await page.mouse.down();
  const pressed = await until("the press to reach the solver", async () => { const t = await status(); return t.G !== 0.2 && t; });
  assert.ok(pressed.G > 0.005 && pressed.G < 0.2, `a press mid-track sets G near 10^-1.5 (${pressed.G})`);
  for (let k = 1; k <= 6; ++k) await page.mouse.move(...at(x(0.5 + 0.05 * k), y));
  await page.mouse.up();
  // The drag's last events may still be on their way when mouse.up() returns: wait for G to
  // settle (the same in two reads 300 ms apart).
  let previous = NaN;
  s = await until("G to follow the drag and settle", async () => {
    const t = await status();
    const settled = t.G === previous && t.G > 0.3;
    previous = t.G;
    await sleep(300);
    return settled && t;
  });
  assert.ok(s.G > 0.5 && s.G < 4, `the solver's G follows the slider to 80% of it (${s.G})`);
  await until("a frame with the new caption", async () => (await region(0, 0, 700, 40)) !== captionBefore);
  await page.screenshot({ path: path.join(outDir, "2_G_dragged.png") });
  console.log(`ok: G slider -> G = ${s.G.toPrecision(4)}, caption changed`);

  // Toggle an effect: the area constraint's part of the triangle stage goes.
  assert.ok(s.stages.some((n) => n.includes("area_constraint")), `area_constraint is a stage (${s.stages})`);
  const ac = widget("effect:area_constraint");
  await page.mouse.click(...at((ac[0] + ac[2]) / 2 - 0.4 * (ac[2] - ac[0]), (ac[1] + ac[3]) / 2));
  s = await until("area_constraint to leave the stages", async () => {
    const t = await status();
    return !t.stages.some((n) => n.includes("area_constraint")) && t;
  });
  assert.equal(s.effects.area_constraint, false);
  assert.ok(s.stages.includes("elasticity"), `the in-plane stage is elasticity alone (${s.stages})`);
  console.log(`ok: area_constraint off -> stages ${s.stages.join(", ")}`);

  // Orbit: drag in the 3-D view. The picture changes; the physics (paused) does not.
  const before = await status();
  const hashBefore = await canvasHash();
  const framesBefore = await framesNow();
  await page.mouse.move(...at(300, 400));
  await page.mouse.down();
  for (let k = 1; k <= 8; ++k) await page.mouse.move(...at(300 + 25 * k, 400 - 5 * k));
  await page.mouse.up();
  await until("a new frame after the orbit", async () => (await framesNow()) > framesBefore);
  await until("the camera to turn", async () => (await status()).camera.azimuth_deg !== before.camera.azimuth_deg);
  await sleep(300);
  const after = await status();
  assert.notEqual(await canvasHash(), hashBefore, "the picture changed");
  assert.equal(after.steps, before.steps, "no step was taken");
  assert.equal(after.t_star, before.t_star);
  assert.equal(after.G, before.G);
  await page.screenshot({ path: path.join(outDir, "3_orbited.png") });
  console.log(`ok: orbit azimuth ${before.camera.azimuth_deg} -> ${after.camera.azimuth_deg}, steps still ${after.steps}`);

  // Garbage on a second socket: dropped and logged, that socket closed, the session unharmed.
  const garbage = await page.evaluate(([b, t]) => new Promise((res) => {
    const w = new WebSocket(b.replace("http", "ws") + "ws?token=" + t);
    w.onopen = () => {
      w.send("hello");
      w.send("m 1e9 5");
      w.send(new Uint8Array([0, 1, 2, 255]));
      w.send("d 10 10 7 " + "x".repeat(2000));
      w.send("k NoSuchKey 1");
    };
    w.onclose = () => res("closed");
    setTimeout(() => res("still open"), 10000);
  }), [base, token]);
  assert.equal(garbage, "closed", "a connection that keeps sending garbage is closed");
  s = await status();
  assert.ok(s.bad_messages >= 3, `bad messages counted (${s.bad_messages})`);
  assert.match(serverErr, /dropped a message "hello": unknown message kind/);

  // Typed input: Ctrl+click turns the slider into a text field; type G = 0.5 and Enter.
  await page.keyboard.down("Control");
  await page.mouse.click(...at(x(0.5), y));
  await page.keyboard.up("Control");
  await page.keyboard.press("Control+a");
  await page.keyboard.type("0.5");
  await page.keyboard.press("Enter");
  s = await until("the typed G", async () => { const t = await status(); return Math.abs(t.G - 0.5) < 1e-6 && t; });
  console.log("ok: G typed into the panel -> 0.5");

  // Play: the session still runs and t* advances; a second viewer gets frames; a closed tab
  // does not stop the session.
  const play = widget("play");
  await page.mouse.click(...at((play[0] + play[2]) / 2, (play[1] + play[3]) / 2));
  s = await until("t* to advance after Play", async () => { const t = await status(); return t.t_star > 0.05 && t; }, 60000);
  assert.equal(s.paused, false);
  const second = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  await second.goto(`${base}?token=${token}`);
  await second.waitForFunction(() => window.rbcx.frames >= 1, null, { timeout: 30000 });
  await until("two viewers", async () => (await status()).clients === 2);
  await second.close();
  await until("one viewer again", async () => (await status()).clients === 1);
  const t1 = (await status()).t_star;
  await sleep(1500);
  const t2 = await status();
  assert.ok(t2.t_star > t1, `the session goes on after a tab closed (t* ${t1} -> ${t2.t_star}; ${JSON.stringify(t2)})`);
  await page.screenshot({ path: path.join(outDir, "4_running.png") });
  console.log(`ok: garbage dropped (${s.bad_messages}), running at t* = ${s.t_star.toFixed(3)}, a second viewer came and went`);

  // SIGTERM: a clean stop, and the results file is whole; the recording still open is written
  // and the checkpoint kept.
  s = await status();
  const rec = widget("record");
  await page.mouse.click(...at((rec[0] + rec[2]) / 2, (rec[1] + rec[3]) / 2));
  await until("a recording open", async () => (await status()).recording);
  await browser.close();
  browser = null;
  server.kill("SIGTERM");
  await Promise.race([exited, sleep(60000)]);
  assert.equal(exitCode, 0, `rbcx serve exits 0 on SIGTERM (got ${exitCode})`);
  const h5 = path.join(outDir, "session", "results.h5");
  assert.ok(fs.existsSync(h5), "results.h5 written");
  const dump = spawnSync("h5dump", ["-a", "/status", h5], { encoding: "utf8" });
  assert.equal(dump.status, 0, `results.h5 opens: ${dump.stderr}`);
  const open = path.join(outDir, "session", "recording_1.toml");
  assert.ok(fs.existsSync(open), "the open recording was written at the stop");
  assert.match(fs.readFileSync(open, "utf8"), /\[capture\][^]*t_end = /);
  assert.ok(fs.existsSync(path.join(outDir, "session", "checkpoint.h5")), "checkpoint.h5 written at the stop");
  console.log("ok: SIGTERM -> exit 0, results.h5 whole, the open recording and the checkpoint written");
  await recordAndReplay();
  await viewResults();
}

// A `rbcx serve` of its own with its page open in a fresh browser: the later checks' set-up.
// stop() closes the browser and sends SIGTERM, and returns the exit code; kill() is for failures.
async function servePage(args, what) {
  const h = { out: "", err: "", code: null };
  h.srv = spawn(rbcx, ["serve", ...args, "--port", "0"], { stdio: ["ignore", "pipe", "pipe"] });
  h.srv.stdout.on("data", (d) => (h.out += d));
  h.srv.stderr.on("data", (d) => (h.err += d));
  h.done = new Promise((r) => h.srv.on("exit", (c, sig) => { h.code = c ?? sig; r(); }));
  h.kill = () => { if (h.code === null) h.srv.kill("SIGKILL"); };
  const url = await until(`${what}'s URL`, () => (h.out.match(/open (http\S+)/) || [])[1], 60000);
  h.base = url.split("?")[0];
  h.token = new URL(url).searchParams.get("token");
  h.status = async () => (await fetch(`${h.base}status?token=${h.token}`)).json();
  browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync"],
  });
  h.page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
  await h.page.goto(url);
  await h.page.waitForFunction(() => window.rbcx.frames >= 1, null, { timeout: 30000 });
  h.stop = async () => {
    await browser.close();
    browser = null;
    h.srv.kill("SIGTERM");
    await Promise.race([h.done, sleep(60000)]);
    return h.code;
  };
  return h;
}

// A recording served: it starts paused at t* = 0 with its t* = 0 changes in force, and its later
// changes wait for Play.
async function serveRecording(recording) {
  let h = null;
  try {
    h = await servePage([recording, "--out", path.join(outDir, "served_recording")], "the recording's server");
    const { page, status } = h;
    let s = await until("the t* = 0 changes", async () => { const t = await status(); return t.G === 0.3 && t; });
    assert.equal(s.paused, true);
    assert.equal(s.t_star, 0);
    assert.equal(s.effects.area_constraint, true, "the later change waits for Play");
    const w = s.panel.widgets.play;
    await page.mouse.click((w[0] + w[2]) / 2, (w[1] + w[3]) / 2);
    s = await until("the timeline's second change", async () => { const t = await status(); return !t.effects.area_constraint && t; }, 90000);
    const at = Number(fs.readFileSync(recording, "utf8").match(/t = ([0-9.eE+-]+)\ndisable = \["area_constraint"\]/)[1]);
    assert.ok(s.t_star >= at - 1e-9, `applied at its t* ${at} (now ${s.t_star})`);
    assert.equal(await h.stop(), 0);
    console.log(`ok: the recording served: paused at t* = 0 with G = 0.3, area_constraint off at t* = ${s.t_star.toFixed(3)} after Play`);
  } finally {
    if (h) h.kill();
  }
}

// A results file: the viewer's timeline scrubs through the snapshots (the picture and t*
// change), and Export PNG / Export movie write what is on screen, whole.
async function viewResults() {
  const dir = path.join(outDir, "results_viewer");
  const run = spawnSync(rbcx, ["run", scene, "--set", "cell.mesh_level=2", "--set", "run.t_end=0.5", "--set",
                               "run.snapshot_every=0.1", "--out", path.join(dir, "run")], { encoding: "utf8", timeout: 300000 });
  assert.equal(run.status, 0, `a short run for the viewer: ${run.stderr}`);
  // Bound to every address, so the server warns what that exposes.
  let h = null;
  try {
    h = await servePage([path.join(dir, "run", "results.h5"), "--host", "0.0.0.0", "--out", path.join(dir, "exports")],
                        "the viewer");
    const { page, status } = h;
    let s = await status();
    assert.match(h.err, /warning: --host 0\.0\.0\.0 exposes this session to the network/);
    assert.equal(s.mode, "results");
    assert.equal(s.snapshots, 6, "t* = 0, 0.1, ..., 0.5");
    assert.equal(s.snapshot, 0);
    const box = await page.locator("#view").boundingBox();
    const click = async (name, fx = 0.5) => {
      const w = s.panel.widgets[name];
      await page.mouse.click(box.x + w[0] + fx * (w[2] - w[0]), box.y + (w[1] + w[3]) / 2);
    };
    const frames0 = await page.evaluate(() => window.rbcx.frames);
    await click("snapshot", 0.98);
    s = await until("the last snapshot", async () => { const t = await status(); return t.snapshot === 5 && t; });
    assert.ok(Math.abs(s.t_star - 0.5) < 0.01, `snapshot 5 is at t* = 0.5 (${s.t_star})`);
    await until("a new frame", async () => (await page.evaluate(() => window.rbcx.frames)) > frames0);
    await page.screenshot({ path: path.join(outDir, "6_results_viewer.png") });
    await click("export png");
    s = await until("the PNG export", async () => { const t = await status(); return t.last_export.endsWith(".png") && t; });
    const png = fs.readFileSync(s.last_export);
    assert.equal(png.toString("latin1", 1, 4), "PNG");
    assert.equal(png.readUInt32BE(16), 1280, "exported at the frame's width");
    assert.equal(png.readUInt32BE(20), 720);
    await click("export movie");
    s = await until("the movie export", async () => { const t = await status(); return t.last_export.endsWith(".mp4") && t; }, 120000);
    const probe = spawnSync("ffprobe", ["-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                        "stream=nb_read_frames", "-of", "csv=p=0", s.last_export], { encoding: "utf8" });
    assert.equal(probe.stdout.trim(), "6", `one movie frame per snapshot (${probe.stdout} ${probe.stderr})`);
    assert.equal(await h.stop(), 0);
    console.log(`ok: results viewer scrubbed to t* = ${s.t_star}, exported ${path.basename(png.length ? "snapshot PNG" : "")} and a 6-frame movie`);
  } finally {
    if (h) h.kill();
    if (h && process.exitCode) console.error(h.err.slice(-2000));
  }
}

// Record a live session with two changes (G typed while paused at t* = 0, the area constraint
// switched off while running), stop, replay it with `rbcx play`: the replay's time series equal
// the live session's results.h5 bit for bit. The server runs with the default threads, as play does.
async function recordAndReplay() {
  const dir = path.join(outDir, "record");
  let h = null;
  try {
    h = await servePage([scene, "--set", "cell.mesh_level=3", "--out", dir], "the recording session");
    const { page, status } = h;
    const box = await page.locator("#view").boundingBox();
    let s = await status();
    const click = async (name, fx = 0.5) => {
      const w = s.panel.widgets[name];
      await page.mouse.click(box.x + w[0] + fx * (w[2] - w[0]), box.y + (w[1] + w[3]) / 2);
    };
    await click("record");
    await until("recording", async () => (await status()).recording);
    // Change 1, at t* = 0: G = 0.3, typed.
    await page.keyboard.down("Control");
    await click("G");
    await page.keyboard.up("Control");
    await page.keyboard.press("Control+a");
    await page.keyboard.type("0.3");
    await page.keyboard.press("Enter");
    await until("G = 0.3", async () => Math.abs((await status()).G - 0.3) < 1e-12);
    await click("play");
    await until("t* > 0.08", async () => (await status()).t_star > 0.08, 60000);
    // Change 2, while running: the area constraint off.
    s = await status();
    await click("effect:area_constraint", 0.1);
    await until("area_constraint off", async () => (await status()).effects.area_constraint === false);
    await until("t* > 0.2", async () => (await status()).t_star > 0.2, 60000);
    s = await status();
    await click("record");
    s = await until("the recording written", async () => { const t = await status(); return t.last_recording && t; });
    await page.screenshot({ path: path.join(outDir, "5_recorded.png") });
    assert.equal(await h.stop(), 0, "the recording server exits 0 on SIGTERM");
    const rec = fs.readFileSync(s.last_recording, "utf8");
    assert.match(rec, /G = 0\.29999999999999999|G = 0\.3\b/, "the typed G is in the recording");
    assert.match(rec, /disable = \["area_constraint"\]/, "the switched effect is in the recording");
    // The replay.
    const replay = path.join(outDir, "replay");
    const play = spawnSync(rbcx, ["play", s.last_recording, "--out", replay], { encoding: "utf8", timeout: 300000 });
    assert.equal(play.status, 0, `rbcx play replays the recording: ${play.stderr}`);
    const cmp = spawnSync("/usr/bin/python3", ["-c", `
import sys, h5py, numpy as np
live, rep = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
n = len(rep["/timeseries/t_star"])
assert n >= 3, n
assert len(live["/timeseries/t_star"]) >= n
for k in rep["/timeseries"]:
    if k == "wall_seconds":
        continue
    a, b = live["/timeseries"][k][:n], rep["/timeseries"][k][:n]
    assert np.array_equal(a, b, equal_nan=True), (k, a, b)
print(n, "rows equal in", len(rep["/timeseries"]) - 1, "series")
`, path.join(dir, "results.h5"), path.join(replay, "results.h5")],
                          { encoding: "utf8", env: { ...process.env, HDF5_USE_FILE_LOCKING: "FALSE" } });
    assert.equal(cmp.status, 0, `the replay's time series equal the live session's: ${cmp.stderr}`);
    console.log(`ok: recorded ${path.basename(s.last_recording)} (t* 0 to ${s.t_star.toFixed(3)}), replayed: ${cmp.stdout.trim()}`);
    await serveRecording(s.last_recording);
  } finally {
    if (h) h.kill();
    if (h && process.exitCode) console.error(h.err.slice(-2000));
  }
}

try {
  await main();
  console.log("all browser checks passed");
} catch (e) {
  console.error("FAILED:", e.message);
  console.error("--- rbcx serve stderr ---\n" + serverErr.slice(-3000));
  if (process.env.RBCX_GDB_ON_FAILURE && exitCode === null)
    console.error(spawnSync("gdb", ["-p", String(server.pid), "-batch", "-ex", "thread apply all bt 12"], { encoding: "utf8" }).stdout);
  process.exitCode = 1;
} finally {
  if (browser) await browser.close().catch(() => {});
  if (exitCode === null) server.kill("SIGKILL");
}
