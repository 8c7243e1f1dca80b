// Drive a `gencompile preview` page in headless Chromium (playwright-core, the system's
// /usr/bin/chromium) through a list of steps, and print what the page showed as JSON.
// Usage: node tools/drive-preview.mjs URL STEPS.json
// STEPS.json: {"scene": path, "downloads": dir, "initial": wait, "steps": [step, ...]}, the
// initial wait ("ready" unless given) being one of the "until"s below, and a step being
//   {"write": text}   write the scene file, then wait for "until"
//   {"slider": name, "value": v} / {"text": name, "value": v}   change a param control
//   {"download": kind}   click an export button and save the file into `downloads`
//   {"drag": [dx, dy]}   drag the mouse across the 3D view (orbit)
//   {"click": selector}
//   {"screenshot": path}
// with "until": "view" (a new 3D view), "render" (its full render), "draft" (its draft
// render), "error" (the diagnostics show an error) or "ready" (view and full render).
import { chromium } from 'playwright-core';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [url, specPath] = process.argv.slice(2);
const spec = JSON.parse(readFileSync(specPath, 'utf8'));
const profile = mkdtempSync(join(tmpdir(), 'gencompile-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  acceptDownloads: true,
  viewport: { width: 1280, height: 900 },
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const errors = [];
const results = [];
try {
  const page = context.pages()[0] || await context.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await until(page, spec.initial ?? 'ready', '', 120000);
  results.push(await look(page, { step: 'load' }, 0));
  for (const step of spec.steps) {
    const before = await page.$eval('#view', (el) => el.dataset.build);
    const t0 = Date.now();
    let download = null;
    if ('write' in step) {
      writeFileSync(spec.scene, step.write);
    } else if ('slider' in step || 'text' in step) {
      const name = step.slider ?? step.text;
      await page.$eval(`#params [name="${name}"]`, (el, v) => {
        el.value = v;
        el.dispatchEvent(new Event(el.type === 'range' ? 'input' : 'change', { bubbles: true }));
      }, String(step.value));
    } else if ('download' in step) {
      const [d] = await Promise.all([page.waitForEvent('download'),
        page.click(`[data-export="${step.download}"]`)]);
      download = join(spec.downloads, d.suggestedFilename());
      await d.saveAs(download);
    } else if ('drag' in step) {
      const box = await page.locator('#view canvas').boundingBox();
      const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + step.drag[0], y + step.drag[1], { steps: 8 });
      await page.mouse.up();
    } else if ('click' in step) {
      await page.click(step.click);
    } else if ('screenshot' in step) {
      await page.screenshot({ path: step.screenshot });
    }
    let ms = null, viewMs = null;
    if (step.until) {
      const timeout = step.timeout ?? 30000;
      if (['view', 'render', 'draft'].includes(step.until)) {
        await until(page, 'view', before, timeout);
        viewMs = Date.now() - t0;
      }
      await until(page, step.until, before, timeout);
      ms = Date.now() - t0;
    }
    const seen = await look(page, step, ms);
    Object.assign(seen, { download, viewMs });
    results.push(seen);
  }
} catch (e) {
  process.stderr.write(`${e.stack}\npage errors: ${JSON.stringify(errors)}\n`);
  process.exitCode = 1;
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify({ results, errors }, null, 1) + '\n');

async function until(page, what, before, timeout) {
  const opts = { timeout, polling: 10 };
  const build = () => page.waitForFunction((b) => {
    const v = document.querySelector('#view').dataset.build;
    return v !== '' && v !== b;
  }, before, opts);
  const render = (stage) => page.waitForFunction((s) => {
    const v = document.querySelector('#view').dataset.build;
    const img = document.querySelector('#render');
    return v !== '' && img.dataset.build === v && (s === 'draft' || img.dataset.stage === 'full');
  }, stage, opts);
  if (what === 'view') return build();
  if (what === 'render' || what === 'draft') return render(what);
  if (what === 'ready') return render('full');
  if (what === 'error') {
    return page.waitForFunction(() =>
      document.querySelector('#status').classList.contains('error'), null, opts);
  }
  throw new Error(`unknown wait '${what}'`);
}

// What the page shows: the pixels of both views (the share that is not the 3D view's
// background colour, and mean colours), the status, diagnostics, params and command line.
async function look(page, step, ms) {
  return page.evaluate(([step, ms]) => {
    const bg = getComputedStyle(document.querySelector('#view')).backgroundColor
      .match(/\d+/g).map(Number);
    function stats(el, w, h) {
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const g = c.getContext('2d');
      g.drawImage(el, 0, 0, w, h);
      const d = g.getImageData(0, 0, w, h).data;
      let fg = 0; const mean = [0, 0, 0]; const fgMean = [0, 0, 0];
      for (let i = 0; i < d.length; i += 4) {
        const px = [d[i], d[i + 1], d[i + 2]];
        for (let k = 0; k < 3; k++) mean[k] += px[k];
        if (Math.abs(px[0] - bg[0]) + Math.abs(px[1] - bg[1]) + Math.abs(px[2] - bg[2]) > 12) {
          fg++;
          for (let k = 0; k < 3; k++) fgMean[k] += px[k];
        }
      }
      const n = d.length / 4;
      return { fraction: fg / n, mean: mean.map((x) => x / n),
        fgMean: fgMean.map((x) => (fg ? x / fg : 0)) };
    }
    const canvas = document.querySelector('#view canvas');
    const img = document.querySelector('#render');
    return {
      step, ms,
      view: { build: document.querySelector('#view').dataset.build,
        ...stats(canvas, canvas.width, canvas.height) },
      render: img.naturalWidth ? { build: img.dataset.build, stage: img.dataset.stage,
        width: img.naturalWidth, height: img.naturalHeight,
        ...stats(img, img.naturalWidth, img.naturalHeight) } : null,
      status: document.querySelector('#status').textContent,
      diagnostics: document.querySelector('#diagnostics').textContent,
      command: document.querySelector('#command').textContent,
      params: [...document.querySelectorAll('#params input')].map((i) =>
        ({ name: i.name, type: i.type, value: i.value, min: i.min, max: i.max, step: i.step })),
    };
  }, [step, ms]);
}
