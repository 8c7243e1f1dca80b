// Render glb files with three.js in headless Chromium, in one browser session.
// usage: node render.mjs JOB.json   where JOB is {"width": W, "height": H, "chromium": path,
//   "scenes": [{"glb": path, "png": path}]}; prints one JSON line per scene.
import { readFileSync, writeFileSync, mkdtempSync, rmSync } from "node:fs";
import { createServer } from "node:http";
import { tmpdir } from "node:os";
import { join, dirname, resolve, extname } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "..", "..");
const job = JSON.parse(readFileSync(process.argv[2], "utf8"));
const types = { ".js": "text/javascript", ".html": "text/html", ".glb": "model/gltf-binary" };

// Only this page, three.js and the job's glb files are served, on the loopback address.
const files = new Map(job.scenes.map((s, i) => [`/glb/${i}.glb`, s.glb]));
const server = createServer((req, res) => {
  const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
  let file = null;
  if (path === "/page.html") file = join(here, "page.html");
  else if (path.startsWith("/three/") && !path.includes("..")) {
    file = join(root, "node_modules", "three", path.slice(7));
  } else if (files.has(path)) file = files.get(path);
  try {
    const body = readFileSync(file);
    res.writeHead(200, { "content-type": types[extname(file)] || "application/octet-stream" });
    res.end(body);
  } catch {
    res.writeHead(404); res.end();
  }
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const base = `http://127.0.0.1:${server.address().port}`;

const profile = mkdtempSync(join(tmpdir(), "gencompile-chromium-"));
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: job.chromium, headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
});
let failed = 0;
try {
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => {   // what GLTFLoader or three.js reports; not the driver's notes
    if ((m.type() === "error" || m.type() === "warning") && !m.text().startsWith("[.WebGL")) errors.push(m.text());
  });
  await page.goto(`${base}/page.html`);
  await page.waitForFunction(() => window.ready === true);
  for (const [i, s] of job.scenes.entries()) {
    errors.length = 0;
    const start = Date.now();
    try {
      const r = await page.evaluate(([url, w, h]) => window.renderGlb(url, w, h),
                                    [`${base}/glb/${i}.glb`, job.width, job.height]);
      writeFileSync(s.png, Buffer.from(r.png.split(",")[1], "base64"));
      console.log(JSON.stringify({ glb: s.glb, info: r.info, ms: Date.now() - start,
                                   messages: [...errors] }));
    } catch (e) {
      failed++;
      console.log(JSON.stringify({ glb: s.glb, error: String(e), messages: [...errors] }));
    }
  }
} finally {
  await browser.close();
  server.close();
  rmSync(profile, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
