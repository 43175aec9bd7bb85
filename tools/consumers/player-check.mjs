// Loads dancenet web player pages (dancenet generate --out X.html, dancenet view) in Debian's
// chromium, headless with WebGL through SwiftShader, driven over the DevTools protocol by
// puppeteer-core (no browser is downloaded), and reports what the page did as JSON on stdout:
// console errors, requests that left the page (it must need no network), the audio's
// duration, the dancers, and after seeking to each time the scene's bone world positions and
// the count shown, read through the page's window.dancenet hook; optionally a screenshot, and
// a short playback.
// tests/export/player_browser_test.cpp compares the numbers with our forward kinematics.
//
// Usage: node player-check.mjs SPEC.json
//   SPEC = {"pages": [{"path": "/abs/page.html", "times": [0, 1.5],
//                      "screenshot": "/abs/shot.png", "shot_time": 2.0,
//                      "play_ms": 600, "speed": 0.5}]}   (speed: picked in the page's menu first)
// Environment: CHROMIUM (default /usr/bin/chromium).
import fs from 'node:fs';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

const spec = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // Debian 12's chromium in a container: no sandbox as root; WebGL on ANGLE's SwiftShader
  // (a CPU renderer), which chromium only offers to pages when told it is wanted.
  args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--ignore-gpu-blocklist', '--autoplay-policy=no-user-gesture-required', '--mute-audio'],
  defaultViewport: { width: 960, height: 600 },
});
const report = { pages: [] };
try {
  for (const p of spec.pages) {
    const page = await browser.newPage();
    const errors = [], external = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url().slice(0, 80)}`));
    page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) external.push(r.url()); });
    await page.goto(pathToFileURL(p.path).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.dancenet !== undefined, { timeout: 60000 });
    await page.evaluate(() => window.dancenet.ready);
    const out = await page.evaluate(() => ({
      duration: dancenet.duration, dancers: dancenet.dancers,
      beats: dancenet.beats.length, downbeats: dancenet.downbeats.length, phrase_starts: dancenet.phraseStarts.length,
    }));
    out.path = p.path;
    out.samples = [];
    const positions = () => page.evaluate(() => dancenet.dancers.map((_, i) => dancenet.boneWorldPositions(i)));
    for (const t of p.times || []) {
      const time = await page.evaluate((s) => dancenet.seek(s), t);
      out.samples.push({ requested: t, time, positions: await positions(), count: await page.evaluate(() => dancenet.count),
                         shown: await page.evaluate(() => document.getElementById('count').textContent) });
    }
    if (p.screenshot) {
      await page.evaluate((s) => dancenet.seek(s), p.shot_time || 0);
      await page.screenshot({ path: p.screenshot });
    }
    if (p.play_ms) {  // the play button, then pause: the song's clock moved the dance
      await page.evaluate(() => dancenet.seek(0));
      if (p.speed) await page.select('#speed', String(p.speed));
      await page.click('#play');
      await new Promise((r) => setTimeout(r, p.play_ms));
      await page.click('#play');
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      out.played = { time: await page.evaluate(() => dancenet.time), speed: await page.evaluate(() => dancenet.speed),
                     positions: await positions() };
    }
    out.errors = errors;
    out.external = external;
    report.pages.push(out);
    await page.close();
  }
} finally {
  await browser.close();
}
console.log(JSON.stringify(report));
