// Measures, does not judge: how long the page takes from navigation to its first frame,
// how much it transfers (as served here, uncompressed, and what gzip -9 would make of each
// file, as a server that compresses would send it), and how long its frames take (the
// desktop's --bench-frames, in the page: gimbalLab.timeFrames). Fails only when the page
// does not load, reports an error or times no frames.
import fs from "node:fs";
import path from "node:path";
import zlib from "node:zlib";

import {openPage, openScene, pageState} from "../browser.mjs";
import {jsonDifference} from "../json.mjs";

// Runs in the page before its scripts: notes the time (ms since navigation start) of the
// first animation frame at which the app has drawn a frame, so to within one frame.
function noteFirstFrame() {
  const look = () => {
    if (window.gimbalLab && window.gimbalLab.frames >= 1) window.firstFrameMs = performance.now();
    else requestAnimationFrame(look);
  };
  requestAnimationFrame(look);
}

const kB = (bytes) => `${(bytes / 1024).toFixed(1)} KiB`;
const TIMED_FRAMES = 20;  // of each kind; a still frame takes some 130 ms in Chromium here

// The frame times of gunner-25 at the golden's size, as `gimbal-lab window --bench-frames`
// gives them on the desktop: the floor (the panels alone), the state unchanged, the sweep
// playing as moving frames and at full quality, each a median with its ratio to the floor.
async function logFrameTimes(browser, siteUrl, check, log) {
  const page = await openScene(browser, siteUrl, "preset=gunner-25");
  const before = await pageState(page);
  const lines = (await page.evaluate((n) => window.gimbalLab.timeFrames(n), TIMED_FRAMES))
                    .trim().split("\n");
  const after = await pageState(page);
  const changed = jsonDifference(after, before, 0);
  check(!changed, `timeFrames did not put the state back: ${changed}`);
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
  check(lines.length === 4 && lines.every((line) => /median \d+\.\d+ ms/.test(line)),
        `timeFrames gave no four frame times: ${lines.join(" / ")}`);
  for (const line of lines) log(line);
}

export default async function timing({browser, siteUrl, site, check, log}) {
  const page = await openPage(browser, `${siteUrl}index.html#preset=gunner-80`,
                              {onNewDocument: noteFirstFrame});
  await page.waitForFunction(() => window.firstFrameMs !== undefined, {timeout: 10000});
  const measured = await page.evaluate(() => {
    const entries = [...performance.getEntriesByType("navigation"),
                     ...performance.getEntriesByType("resource")];
    return {
      firstFrameMs: window.firstFrameMs,
      files: entries.map((e) => ({
        name: new URL(e.name).pathname.replace(/^\//, "") || "index.html",
        transfer: e.transferSize, body: e.encodedBodySize,
        startMs: e.startTime, doneMs: e.responseEnd})),
    };
  });
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();

  // index.html preloads its three files: they are asked for together, while the page checks
  // that WebGL2 exists by making a context (which starts the software renderer), not after it.
  log(`first frame ${measured.firstFrameMs.toFixed(0)} ms after navigation start ` +
      `(${await browser.version()}, no cache)`);
  const siteFiles = new Set(fs.readdirSync(site));
  const rows = [["file", "asked at", "loaded at", "transferred", "body", "gzip -9", "gzip/body"]];
  const total = {transfer: 0, body: 0, gzip: 0};
  for (const file of measured.files.filter((file) => siteFiles.has(file.name))) {
    const gzip = zlib.gzipSync(fs.readFileSync(path.join(site, file.name)), {level: 9}).length;
    total.transfer += file.transfer;
    total.body += file.body;
    total.gzip += gzip;
    rows.push([file.name, `${file.startMs.toFixed(0)} ms`, `${file.doneMs.toFixed(0)} ms`,
               kB(file.transfer), kB(file.body), kB(gzip),
               `${((gzip / file.body) * 100).toFixed(0)} %`]);
  }
  rows.push(["total", "", "", kB(total.transfer), kB(total.body), kB(total.gzip),
             `${((total.gzip / total.body) * 100).toFixed(0)} %`]);
  const widths = rows[0].map((_, c) => Math.max(...rows.map((row) => row[c].length)));
  for (const row of rows) {
    log(row.map((cell, c) => (c === 0 ? cell.padEnd(widths[c]) : cell.padStart(widths[c])))
           .join("  "));
  }
  // What else the browser asked for (nothing: the page names its icon, so there is no
  // favicon.ico request), and files of the site it did not fetch.
  const fetched = new Set(measured.files.map((file) => file.name));
  for (const name of fetched) {
    if (!siteFiles.has(name)) log(`also asked for: ${name} (not in the site)`);
  }
  for (const name of siteFiles) if (!fetched.has(name)) log(`not fetched: ${name}`);

  await logFrameTimes(browser, siteUrl, check, log);
}
