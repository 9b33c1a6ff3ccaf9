// Opens a page that `atamp run --render FILE.html` wrote in headless Chromium, offline, and
// reports what the viewer shows at the plan's start and end: the gripper's position by the
// page's own kinematics (urdf-loader), the action under way, and a screenshot of each.
// Usage: node viewer/test/probe.mjs PAGE.html OUT-DIR; prints one JSON object on stdout.
// Chromium is $ATAMP_CHROMIUM, else /usr/bin/chromium (Debian's `chromium`).

import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';
import { resolve, join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [page_path, out] = process.argv.slice(2);
if (!page_path || !out) {
  console.error('usage: node viewer/test/probe.mjs PAGE.html OUT-DIR');
  process.exit(2);
}
const executable = process.env.ATAMP_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(executable)) {
  console.error(`no Chromium at ${executable}: install Debian's \`chromium\` (scripts/install-viewer.sh) or set ATAMP_CHROMIUM`);
  process.exit(2);
}

const browser = await chromium.launch({
  executablePath: executable,
  // No GPU here: WebGL runs on SwiftShader, which newer Chromium enables only when asked.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, offline: true });
  const page = await context.newPage();
  const errors = [];
  const requests = [];
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  // Anything fetched beside the page itself would fail when the page is mailed or opened elsewhere.
  page.on('request', (request) => {
    if (request.url() !== pathToFileURL(resolve(page_path)).href) requests.push(request.url());
  });
  await page.goto(pathToFileURL(resolve(page_path)).href);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 30000 });
  const at = async (which) => {
    const t = which === 'start' ? 0 : await page.evaluate(() => window.atampViewer.duration);
    const seen = await page.evaluate((t) => {
      window.atampViewer.seek(t);
      return { t, tip: window.atampViewer.tip(), action: window.atampViewer.action() };
    }, t);
    const screenshot = join(out, `${which}.png`);
    await page.screenshot({ path: screenshot });
    return {
      t: seen.t,
      tip: seen.tip,
      action: seen.action && seen.action.action,
      label: await page.locator('#atamp-action').textContent(),
      screenshot,
    };
  };
  const start = await at('start');
  const end = await at('end');
  const duration = await page.evaluate(() => window.atampViewer.duration);
  console.log(JSON.stringify({ duration, start, end, errors, requests }));
} finally {
  await browser.close();
}
