// `rbcx bench serve` (src/app/cmd_bench_serve.cpp runs this): drives the page of `rbcx serve` in
// Debian's headless chromium while the solver runs a level-3 cell, and prints one JSON object:
//   fps            frames per second drawn in the page at WxH;
//   latency_ms     from a G-slider press sent by the page to the first frame drawn with the new G
//                  (median and all samples), the solver running;
//   bytes_per_frame, render_ms (server side);
//   steps_per_second with and without a viewer, measured alternately in the same run, and their
//                  ratio (what a viewer costs the solver);
//   remote_viewer  the same with a viewer whose decoding and drawing happen elsewhere: a socket
//                  in a blank page takes every frame and draws none, so this machine pays only
//                  for rendering, encoding and sending (a browser on a laptop over an SSH tunnel,
//                  the intended use); its frames per second and steps per second, alternated
//                  with the same no-viewer rate.
//   socket_viewer  the same once chromium has closed, with the socket in this node process
//                  (node's WebSocket; frames counted, nothing decoded): a blank chromium page
//                  on the same 2 cores still spends CPU time on every frame it receives, which a
//                  browser elsewhere would not; client_cpu is what this process took, as a
//                  fraction of one core, while it watched.
// usage: node bench_serve.mjs RBCX SCENE SECONDS [serve options...]
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";

const [rbcx, scene, secondsArg, ...extra] = process.argv.slice(2);
const seconds = Number(secondsArg || 10);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const srv = spawn(rbcx, ["serve", scene, "--port", "0", "--out", "/tmp/rbcx-bench-serve", ...extra],
                  { stdio: ["ignore", "pipe", "inherit"] });
let out = "";
srv.stdout.on("data", (d) => (out += d));
const fail = (m) => { console.error("bench serve: " + m); srv.kill("SIGKILL"); process.exit(1); };
const t0 = Date.now();
while (!/open (http\S+)/.test(out)) {
  if (Date.now() - t0 > 60000) fail("no URL from rbcx serve");
  await sleep(100);
}
const url = out.match(/open (http\S+)/)[1], base = url.split("?")[0], token = new URL(url).searchParams.get("token");
const status = async () => (await fetch(`${base}status?token=${token}`)).json();
const browser = await chromium.launch({
  executablePath: process.env.RBCX_CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"],
});
const open = async () => {
  const page = await browser.newPage({ viewport: { width: 1300, height: 800 } });
  await page.goto(url);
  await page.waitForFunction(() => window.rbcx.frames >= 1, null, { timeout: 30000 });
  return page;
};
let page = await open();
let s = await status();
const w = s.panel.widgets;
const mid = (r, f = 0.5) => [r[0] + f * (r[2] - r[0]), (r[1] + r[3]) / 2];
const [px, py] = mid(w.play);
await page.evaluate(([x, y]) => { window.rbcx.send(`m ${x} ${y}`); window.rbcx.send(`d ${x} ${y} 0`); window.rbcx.send(`u ${x} ${y} 0`); }, [px, py]);
await sleep(3000);

// Frames per second and bytes per frame while the solver runs.
const f0 = await page.evaluate(() => [window.rbcx.frames, window.rbcx.bytes]);
const s0 = await status();
await sleep(seconds * 1000);
const f1 = await page.evaluate(() => [window.rbcx.frames, window.rbcx.bytes]);
const s1 = await status();
const fps = (f1[0] - f0[0]) / seconds, bytes = (f1[1] - f0[1]) / Math.max(1, f1[0] - f0[0]);

// Latency: a press on the G slider, alternately at 40% and 60% of it, sent with its time; the
// first frame whose caption's G part differs from the frame before the press ends it.
const lat = [];
for (let k = 0; k < 8; ++k) {
  const [gx, gy] = mid(w.G, k % 2 ? 0.4 : 0.6);
  const ms = await page.evaluate(([x, y]) => new Promise((resolve) => {
    const c = document.getElementById("view"), ctx = c.getContext("2d");
    const region = () => Array.from(ctx.getImageData(0, 0, 95, 40).data).join(",");
    const before = region();
    const t = performance.now();
    window.rbcx.onframe = () => { if (region() !== before) { window.rbcx.onframe = null; resolve(performance.now() - t); } };
    window.rbcx.send(`m ${x} ${y}`);
    window.rbcx.send(`d ${x} ${y} 0`);
    window.rbcx.send(`u ${x} ${y} 0`);
    setTimeout(() => resolve(-1), 10000);
  }), [gx, gy]);
  if (ms >= 0) lat.push(ms);
  await sleep(300);
}
lat.sort((a, b) => a - b);
// Put G back where the scene had it.
const g0 = s.G;

// The solver with and without a viewer, alternately, in the same run.
const rate = async () => {
  const a = await status(), t = Date.now();
  await sleep(seconds * 1000);
  const b = await status();
  return (b.steps - a.steps) / ((Date.now() - t) / 1000);
};
const withViewer = [], without = [];
for (let round = 0; round < 2; ++round) {
  withViewer.push(await rate());
  await page.close();
  await sleep(500);
  without.push(await rate());
  page = await open();
}
await page.close();

// A remote viewer: frames taken off the socket and counted, not decoded or drawn.
const openRemote = async () => {
  const p = await browser.newPage();
  await p.goto(`${base}status?token=${token}`);
  await p.evaluate((tok) => new Promise((resolve) => {
    window.got = 0;
    const ws = new WebSocket(`ws://${location.host}/ws?token=${encodeURIComponent(tok)}`);
    ws.binaryType = "arraybuffer";
    ws.onmessage = () => { window.got++; };
    ws.onopen = () => resolve();
  }), token);
  await sleep(1000);
  return p;
};
const remote = [], remoteWithout = [], remoteFps = [];
for (let round = 0; round < 2; ++round) {
  const p = await openRemote();
  const g0 = await p.evaluate(() => window.got), t = Date.now();
  remote.push(await rate());
  remoteFps.push((await p.evaluate(() => window.got) - g0) / ((Date.now() - t) / 1000));
  await p.close();
  await sleep(500);
  remoteWithout.push(await rate());
}
await browser.close();

// The socket viewer, in this process.
const openSocket = async () => {
  const ws = new WebSocket(`${base.replace("http", "ws")}ws?token=${encodeURIComponent(token)}`);
  ws.binaryType = "arraybuffer";
  ws.got = 0;
  ws.onmessage = () => { ws.got++; };
  await new Promise((resolve, reject) => { ws.onopen = resolve; ws.onerror = reject; });
  await sleep(1000);
  return ws;
};
const sock = [], sockWithout = [], sockFps = [], sockCpu = [];
for (let round = 0; round < 2; ++round) {
  const ws = await openSocket();
  const g0 = ws.got, t = Date.now(), c0 = process.cpuUsage();
  sock.push(await rate());
  const c = process.cpuUsage(c0), dt = (Date.now() - t) / 1000;
  sockFps.push((ws.got - g0) / dt);
  sockCpu.push((c.user + c.system) / 1e6 / dt);
  ws.close();
  await sleep(500);
  sockWithout.push(await rate());
}
srv.kill("SIGTERM");
const median = (v) => { const x = [...v].sort((a, b) => a - b); return x.length ? x[Math.floor(x.length / 2)] : null; };
const mean = (v) => v.reduce((a, b) => a + b, 0) / v.length;
console.log(JSON.stringify({
  width: s1.frame.width, height: s1.frame.height, mesh_level: s1.mesh_level, G_initial: g0,
  fps, bytes_per_frame: Math.round(bytes), render_ms: s1.render_ms,
  latency_ms: { median: median(lat), samples: lat },
  steps_per_second: { with_viewer: withViewer, without_viewer: without,
                      ratio: mean(withViewer) / mean(without) },
  remote_viewer: { fps: remoteFps, steps_per_second: remote, without_viewer: remoteWithout,
                   ratio: mean(remote) / mean(remoteWithout) },
  socket_viewer: { fps: sockFps, steps_per_second: sock, without_viewer: sockWithout,
                   ratio: mean(sock) / mean(sockWithout), client_cpu: sockCpu },
  solver_steps_during_fps: s1.steps - s0.steps,
}));
