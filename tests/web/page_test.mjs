// The page in a browser: serves the browser build from 127.0.0.1 with
// python3 -m http.server, opens it in chromium-headless-shell on SwiftShader,
// lets the default scene (pinned2) run, then checks a screenshot (the cloth's
// colour on the right, the settings panel on the left) and reads the page's
// counters (window.clothsim_status), printing its realtime factor. Then a
// scene file dropped onto the canvas opens, P pauses, S offers a PNG download,
// V twice offers the recorded PNG frames, E twice the exported OBJ frames,
// and ?solver=xpbd in the address runs the other solver.
//   node page_test.mjs SITE_DIR OUT_DIR [SECONDS]
// Exits 77 (skipped) when the site or the browser is missing. The DevTools
// protocol is spoken over a WebSocket written out here: node 18 and 20 have none.
import { spawn, execFileSync } from "node:child_process";
import crypto from "node:crypto";
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import zlib from "node:zlib";

const [site, out, seconds_arg] = process.argv.slice(2);
const run_seconds = Number(seconds_arg ?? 8);
const skip = (why) => { console.log("SKIP: " + why); process.exit(77); };
const fail = (why) => { console.error("FAIL: " + why); cleanup(); process.exit(1); };
if (!site || !out) { console.error("usage: node page_test.mjs SITE_DIR OUT_DIR [SECONDS]"); process.exit(2); }
for (const f of ["index.html", "index.js", "index.wasm", "index.data"])
  if (!fs.existsSync(path.join(site, f))) skip(`no ${f} in ${site}; run scripts/build-web.sh`);
const browser_binary = process.env.CLOTHSIM_CHROMIUM || "chromium-headless-shell";
try { execFileSync("sh", ["-c", `command -v ${browser_binary}`]); } catch { skip(`no ${browser_binary} on PATH`); }
fs.mkdirSync(out, { recursive: true });

const children = [];
function cleanup() { for (const c of children) if (c.exitCode === null) c.kill("SIGTERM"); }
process.on("exit", cleanup);

// a child's first stderr/stdout line matching `pattern`, within `ms`
function line_matching(child, pattern, ms, what) {
  return new Promise((resolve, reject) => {
    let text = "";
    const timer = setTimeout(() => reject(new Error(`no ${what} after ${ms} ms: ${text.slice(-500)}`)), ms);
    const look = (chunk) => {
      text += chunk;
      const m = text.match(pattern);
      if (m) { clearTimeout(timer); resolve(m); }
    };
    child.stdout.on("data", look);
    child.stderr.on("data", look);
    child.on("exit", (code) => reject(new Error(`${what}: the process exited (${code}): ${text.slice(-500)}`)));
  });
}

function get_json(url) {
  return new Promise((resolve, reject) => {
    http.get(url, (res) => {
      let body = "";
      res.on("data", (c) => (body += c));
      res.on("end", () => { try { resolve(JSON.parse(body)); } catch (e) { reject(e); } });
    }).on("error", reject);
  });
}

// A WebSocket client for the DevTools protocol: text frames, masked, any length.
class DevTools {
  static connect(ws_url) {
    const url = new URL(ws_url);
    const key = crypto.randomBytes(16).toString("base64");
    return new Promise((resolve, reject) => {
      const req = http.request({ host: url.hostname, port: url.port, path: url.pathname, headers: {
        Connection: "Upgrade", Upgrade: "websocket", "Sec-WebSocket-Version": "13", "Sec-WebSocket-Key": key } });
      req.on("upgrade", (res, socket) => resolve(new DevTools(socket)));
      req.on("error", reject);
      req.end();
    });
  }
  constructor(socket) {
    this.socket = socket;
    this.buffer = Buffer.alloc(0);
    this.pending = new Map();
    this.next_id = 1;
    this.message = [];
    socket.on("data", (data) => this.receive(data));
  }
  receive(data) {
    this.buffer = Buffer.concat([this.buffer, data]);
    for (;;) {
      if (this.buffer.length < 2) return;
      const fin = this.buffer[0] & 0x80, opcode = this.buffer[0] & 0x0f;
      let length = this.buffer[1] & 0x7f, offset = 2;
      if (length === 126) { if (this.buffer.length < 4) return; length = this.buffer.readUInt16BE(2); offset = 4; }
      else if (length === 127) { if (this.buffer.length < 10) return; length = Number(this.buffer.readBigUInt64BE(2)); offset = 10; }
      if (this.buffer.length < offset + length) return;
      const payload = this.buffer.subarray(offset, offset + length);
      this.buffer = this.buffer.subarray(offset + length);
      if (opcode === 1 || opcode === 0) {
        this.message.push(payload);
        if (fin) {
          const reply = JSON.parse(Buffer.concat(this.message).toString("utf8"));
          this.message = [];
          const waiting = this.pending.get(reply.id);
          if (waiting) { this.pending.delete(reply.id); waiting(reply); }
        }
      }
    }
  }
  send(method, params = {}) {
    const id = this.next_id++;
    const text = Buffer.from(JSON.stringify({ id, method, params }));
    const mask = crypto.randomBytes(4);
    const header = text.length < 126 ? Buffer.from([0x81, 0x80 | text.length])
      : Buffer.from([0x81, 0x80 | 126, text.length >> 8, text.length & 0xff]);
    const body = Buffer.from(text.map((b, i) => b ^ mask[i % 4]));
    this.socket.write(Buffer.concat([header, mask, body]));
    return new Promise((resolve, reject) => this.pending.set(id, (reply) =>
      reply.error ? reject(new Error(`${method}: ${reply.error.message}`)) : resolve(reply.result)));
  }
  async evaluate(expression) {
    const r = await this.send("Runtime.evaluate", { expression, returnByValue: true });
    return r.result.value;
  }
}

// An 8-bit RGB or RGBA PNG (what Chromium writes) as { width, height, rgba }.
function decode_png(bytes) {
  let offset = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (offset < bytes.length) {
    const length = bytes.readUInt32BE(offset), type = bytes.toString("ascii", offset + 4, offset + 8);
    const data = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === "IHDR") {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0 || (data[9] !== 2 && data[9] !== 6))
        throw new Error(`PNG format not handled (depth ${data[8]}, colour type ${data[9]}, interlace ${data[12]})`);
      channels = data[9] === 6 ? 4 : 3;
    } else if (type === "IDAT") idat.push(data);
    offset += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, rows = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? rows[y * stride + x - channels] : 0;
      const b = y > 0 ? rows[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? rows[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      rows[y * stride + x] = v & 0xff;
    }
  }
  const at = (x, y) => { const i = (y * width + x) * channels; return [rows[i], rows[i + 1], rows[i + 2]]; };
  return { width, height, at };
}

// fraction of the pixels of a rectangle for which `test(r, g, b)` holds
function fraction(image, x0, y0, x1, y1, test) {
  let n = 0, hits = 0;
  for (let y = y0; y < y1; ++y)
    for (let x = x0; x < x1; ++x, ++n) if (test(...image.at(x, y))) ++hits;
  return hits / n;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const server = spawn("python3", ["-u", "-m", "http.server", "--bind", "127.0.0.1", "0", "-d", site],
                       { stdio: ["ignore", "pipe", "pipe"] });
  children.push(server);
  const port = (await line_matching(server, /port (\d+)/, 10000, "http.server port"))[1];
  const profile = fs.mkdtempSync(path.join(out, "profile-"));
  const browser = spawn(browser_binary, ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox",
    "--remote-debugging-port=0", `--user-data-dir=${profile}`, "--window-size=1024,840", "--hide-scrollbars",
    `http://127.0.0.1:${port}/index.html`], { stdio: ["ignore", "pipe", "pipe"] });
  children.push(browser);
  const browser_port = (await line_matching(browser, /DevTools listening on ws:\/\/[^:]+:(\d+)\//, 30000,
                                             "DevTools address"))[1];
  let target;
  for (let k = 0; k < 50 && !target; ++k, await sleep(200))
    target = (await get_json(`http://127.0.0.1:${browser_port}/json/list`)).find((t) => t.type === "page");
  if (!target) fail("the browser shows no page");
  const page = await DevTools.connect(target.webSocketDebuggerUrl);

  // the page runs until it has shown `run_seconds` of wall time
  let status = null;
  for (const start = Date.now(); Date.now() - start < 120000; await sleep(500)) {
    status = await page.evaluate("window.clothsim_status || null");
    const error = await page.evaluate("document.getElementById('status').className === 'error' ? " +
                                      "document.getElementById('status').textContent : ''");
    if (error) fail("the page says: " + error);
    if (status && status.wall_seconds >= run_seconds) break;
  }
  if (!status || status.wall_seconds < run_seconds) fail("the page did not run: " + JSON.stringify(status));
  const shot = Buffer.from((await page.send("Page.captureScreenshot", { format: "png" })).data, "base64");
  const shot_path = path.join(out, "page.png");
  fs.writeFileSync(shot_path, shot);
  const title = await page.evaluate("document.title");
  console.log(`page: ${JSON.stringify(status)}`);
  console.log(`page: title "${title}"; screenshot ${shot_path}`);

  let failures = 0;
  const check = (ok, what) => { if (!ok) { console.error("FAIL: " + what); ++failures; } };
  check(status.scene === "pinned2.json" && status.solver === "verlet", "not the default scene and solver");
  check(status.simulated_seconds > 0.5 && status.displayed_frames > 10, "the cloth hardly moved");
  check(status.realtime_factor > 0 && status.step_capacity > 0, "no realtime factor reported");
  check(/rtf=\d/.test(title), "the title does not carry the realtime factor");

  const image = decode_png(shot);
  check(image.width === 1024 && image.height >= 800, `screenshot ${image.width} x ${image.height}`);
  // the cloth's terracotta (red well above green and blue) right of the panel
  const cloth = fraction(image, 380, 0, 1024, 800, (r, g, b) => r > g + 40 && r > b + 40);
  // the panel: ImGui's near-black window, white text and blue widgets at the top left
  const panel_bg = fraction(image, 12, 12, 300, 300, (r, g, b) => r < 28 && g < 28 && b < 28);
  const panel_text = fraction(image, 12, 12, 300, 300, (r, g, b) => r > 180 && g > 180 && b > 180);
  const panel_widgets = fraction(image, 12, 12, 300, 300, (r, g, b) => b > r + 40);
  console.log(`page: cloth ${(100 * cloth).toFixed(1)}% of the view; panel background ` +
              `${(100 * panel_bg).toFixed(1)}%, text ${(100 * panel_text).toFixed(1)}%, ` +
              `widgets ${(100 * panel_widgets).toFixed(1)}% of its corner`);
  check(cloth > 0.02, "the cloth's colour is missing");
  check(panel_bg > 0.3 && panel_text > 0.005 && panel_widgets > 0.01, "no settings panel");
  console.log(`realtime factor in Chromium (SwiftShader): ${status.realtime_factor.toFixed(3)} ` +
              `(stepping alone: ${status.step_capacity.toFixed(3)}), ${status.fps.toFixed(1)} fps`);

  // a user's drop: the browser's file API reads the file, the viewer opens it
  const dropped = fs.readFileSync(new URL("../../scene/sphere.json", import.meta.url), "utf8");
  await page.evaluate(`(() => {
    const data = new DataTransfer();
    data.items.add(new File([${JSON.stringify(dropped)}], "dropped-sphere.json"));
    document.getElementById("canvas").dispatchEvent(
      new DragEvent("drop", { dataTransfer: data, bubbles: true, cancelable: true }));
  })()`);
  const wait_for = async (test, ms) => {
    for (const start = Date.now(); Date.now() - start < ms; await sleep(250)) {
      const s = await page.evaluate("window.clothsim_status || null");
      if (s && test(s)) return s;
    }
    return null;
  };
  check(await wait_for((s) => s.scene === "dropped-sphere.json", 20000), "the dropped scene did not open");

  // P pauses: the simulated time stands still
  const press = async (letter) => {
    const code = letter.toUpperCase().charCodeAt(0);
    for (const type of ["keyDown", "keyUp"])
      await page.send("Input.dispatchKeyEvent", { type, key: letter, code: "Key" + letter.toUpperCase(),
                                                  windowsVirtualKeyCode: code, nativeVirtualKeyCode: code });
  };
  await press("p");
  await sleep(1000);
  const paused = await page.evaluate("window.clothsim_status.simulated_seconds");
  await sleep(1500);
  const later = await page.evaluate("window.clothsim_status");
  check(later.simulated_seconds === paused, `P did not pause (${paused} s, then ${later.simulated_seconds} s)`);

  // S: the screenshot becomes a download (the link's click is caught here: its name and bytes)
  await page.evaluate(`(() => {
    window.caught_downloads = [];
    HTMLAnchorElement.prototype.click = function () {
      const name = this.download;
      fetch(this.href).then((r) => r.arrayBuffer()).then((b) => {
        const head = Array.from(new Uint8Array(b.slice(0, 4)));
        window.caught_downloads.push({ name, bytes: b.byteLength, png: head.join() === "137,80,78,71",
                                       text: new TextDecoder().decode(b.slice(0, 200)) });
      });
    };
  })()`);
  await press("s");
  let download = null;
  for (const start = Date.now(); Date.now() - start < 20000 && !download; await sleep(250))
    download = await page.evaluate("window.caught_downloads[0] || null");
  console.log(`page: S offered ${JSON.stringify(download && { ...download, text: undefined })}`);
  check(download && /^clothsim-.*\.png$/.test(download.name) && download.png && download.bytes > 10000,
        "S offered no PNG screenshot download");

  // V while paused records a PNG a displayed frame; the second V offers them
  const downloads_after = async (letter, wait_ms) => {
    await page.evaluate("window.caught_downloads = []");
    await press(letter);
    await sleep(wait_ms);
    await press(letter);
    let caught = [];
    for (let last = -1, start = Date.now(); Date.now() - start < 20000; await sleep(500)) {
      caught = await page.evaluate("window.caught_downloads");
      if (caught.length > 0 && caught.length === last) break;  // settled
      last = caught.length;
    }
    return caught;
  };
  const frames = await downloads_after("v", 1500);
  console.log(`page: V offered ${frames.length} files, the first ${JSON.stringify(frames[0]?.name)}`);
  check(frames.length >= 1 && frames.every((f) => f.png && /\.png$/.test(f.name) && f.bytes > 10000),
        "V then V offered no PNG frames");
  // E while running exports an OBJ a simulated frame; the second E offers them
  await press("p");
  const objs = await downloads_after("e", 2000);
  const mass_lines = (f) => (f.text.match(/^v /gm) || []).length;
  console.log(`page: E offered ${objs.length} files, the first ${JSON.stringify(objs[0]?.name)}`);
  check(objs.length >= 2 && objs.every((f) => /\.obj$/.test(f.name) && !f.png && mass_lines(f) >= 2),
        "E then E offered no OBJ frames (files of v lines)");

  // the other solver, from the address
  await page.send("Page.navigate", { url: `http://127.0.0.1:${port}/index.html?scene=sphere&solver=xpbd` });
  const xpbd = await wait_for((s) => s.solver === "xpbd" && s.simulated_seconds > 0.1, 60000);
  check(xpbd && xpbd.scene === "sphere.json", "?scene=sphere&solver=xpbd did not run the xpbd solver on sphere");
  if (xpbd) console.log(`page: sphere under xpbd: ${JSON.stringify(xpbd)}`);
  await page.send("Browser.close").catch(() => {});
  cleanup();
  process.exit(failures ? 1 : 0);
}

main().catch((e) => fail(e.message));
