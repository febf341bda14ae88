// The browser's session files (app/web/session_files_web.cpp): Ctrl+S downloads the state
// as gimbal-lab-state.json, Ctrl+O opens the page's file picker (#statefile) and loads the
// file chosen (a bad one changes nothing and says why), F12 downloads the app's framebuffer
// as a PNG. The app reports each in gimbalLab.status.
import {execFileSync} from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

import {BROWSERS, chooseFile, focusCanvas, openPage, openScene, pageState, pressAndSettle,
        settle} from "../browser.mjs";
import {catchDownloads} from "../downloads.mjs";
import {judge} from "../golden.mjs";
import {decodePng, readPng} from "../images.mjs";
import {jsonDifference} from "../json.mjs";
import {rowHeight, writeEvidence} from "./goldens.mjs";

const STATE_FILE = "gimbal-lab-state.json";

// Files that must not load: a value of the wrong type, and text that is no JSON at all.
const BAD_FILES = {"bad-elevation.json": '{"gunner": {"elevation": "high"}}',
                   "not-json.json": "not json"};

const status = (page) => page.evaluate(() => window.gimbalLab.status);

export default async function files({browser, browserName, siteUrl, goldens, out, check,
                                      log}) {
  const downloads = await catchDownloads(browser, BROWSERS[browserName].protocol);
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), "gimbal-lab-files-"));
  try {
    const saved = await save();
    if (saved) await load(saved);
    await screenshot();
    await record();
  } finally {
    fs.rmSync(folder, {recursive: true, force: true});
    await downloads.close();
  }

  // gunner-80 with key 1 (the gunner's snaps are 0°, 25°, 80°, 90°: elevation 25°), then
  // Ctrl+S. Returns the state saved, or null when there is none.
  async function save() {
    const page = await openScene(browser, siteUrl, "preset=gunner-80");
    await pressAndSettle(page, "1");
    const state = await pageState(page);
    const download = downloads.next();
    await pressAndSettle(page, "s", "Control");
    const {name, bytes} = await download;
    const said = await status(page);
    check(page.problems.length === 0, `save: ${page.problems.join("; ")}`);
    await page.close();
    log(`Ctrl+S: ${name}, ${bytes.length} bytes; "${said}"`);
    check(state.gunner.elevation === 25,
          `key 1 set the elevation to ${state.gunner.elevation}°, not 25°`);
    check(name === STATE_FILE, `Ctrl+S downloaded ${name}, not ${STATE_FILE}`);
    check(said === `downloaded the state as ${STATE_FILE}`,
          `after Ctrl+S gimbalLab.status is "${said}"`);
    let json;
    try {
      json = JSON.parse(bytes.toString("utf8"));
    } catch (error) {
      check(false, `the downloaded ${name} is no JSON: ${error.message}`);
      return null;
    }
    check(json.gunner?.elevation === 25,
          `the downloaded state's gunner elevation is ${json.gunner?.elevation}, not 25`);
    const difference = jsonDifference(state, json);
    check(difference === null, `the downloaded state is not the page's: ${difference}`);
    fs.writeFileSync(path.join(folder, STATE_FILE), bytes);
    return json;
  }

  // The saved file into a fresh gunner-25 (elevation and target at 25°, where the file has
  // the target at 80°), then the bad files into that page.
  async function load(saved) {
    const page = await openScene(browser, siteUrl, "preset=gunner-25");
    check(jsonDifference(saved, await pageState(page)) !== null,
          "gunner-25's state is the one saved: loading it would show nothing");
    const said = await chooseFile(page, path.join(folder, STATE_FILE));
    log(`Ctrl+O ${STATE_FILE}: "${said}"`);
    check(said === `loaded the state from ${STATE_FILE}`,
          `after loading ${STATE_FILE} gimbalLab.status is "${said}"`);
    const loaded = await pageState(page);
    const difference = jsonDifference(saved, loaded);
    check(difference === null, `the state loaded is not the state saved: ${difference}`);

    for (const [name, text] of Object.entries(BAD_FILES)) {
      fs.writeFileSync(path.join(folder, name), text);
      const bad = await chooseFile(page, path.join(folder, name));
      log(`Ctrl+O ${name}: "${bad}"`);
      check(bad.startsWith(`could not load the state from ${name}: `) &&
            bad.endsWith("; kept the current state"),
            `after loading ${name} (${JSON.stringify(text)}) gimbalLab.status is "${bad}"`);
      const kept = jsonDifference(loaded, await pageState(page));
      check(kept === null, `loading ${name} changed the state: ${kept}`);
    }
    check(page.problems.length === 0, `load: ${page.problems.join("; ")}`);
    await page.close();
  }

  // F12 on gunner-80: the app's framebuffer, which has neither the first-start hint nor the
  // message (they are drawn on the screen only), so this page keeps its hint. The panel's
  // "screenshot" button has no widget rect to click by.
  async function screenshot() {
    const page = await openPage(browser, `${siteUrl}index.html#preset=gunner-80`);
    await settle(page);
    await focusCanvas(page);
    const download = downloads.next();
    await pressAndSettle(page, "F12");
    const {name, bytes} = await download;
    const said = await status(page);
    const canvas = await page.$eval("#canvas", (c) => ({width: c.width, height: c.height}));
    const height = await rowHeight(page);
    check(page.problems.length === 0, `screenshot: ${page.problems.join("; ")}`);
    await page.close();
    log(`F12: ${name}, ${bytes.length} bytes; "${said}"`);
    check(/^gimbal-lab-\d{8}-\d{6}\.png$/.test(name),
          `F12 downloaded ${name}, not gimbal-lab-YYYYMMDD-HHMMSS.png`);
    check(said === `downloaded the screenshot as ${name}`,
          `after F12 gimbalLab.status is "${said}"`);
    const image = decodePng(bytes);
    check(image.width === canvas.width && image.height === canvas.height,
          `the screenshot is ${image.width}×${image.height}, the canvas ` +
          `${canvas.width}×${canvas.height}`);
    const verdict = judge(image, readPng(path.join(goldens, "gunner-80.png")), height);
    log(`F12 against gunner-80: ${verdict.summary}`);
    check(verdict.pass, () => `the F12 screenshot does not match the gunner-80 golden: ` +
                              `${verdict.summary}; ` +
                              writeEvidence(out, "files-f12", image, verdict.result.diff));
  }

  // Ctrl+R on a one-second rates run: the run from 0 to its end at 25 frames a second, 26
  // frames at the canvas's size, downloaded as one looping GIF (read back by PIL).
  async function record() {
    const state = {scene: "rates", rates: {duration: 1, time: 0}};
    const fragment = "state=" + Buffer.from(JSON.stringify(state)).toString("base64url");
    const page = await openScene(browser, siteUrl, fragment);
    await focusCanvas(page);
    const download = downloads.next(120000);
    await pressAndSettle(page, "r", "Control");
    const {name, bytes} = await download;
    await settle(page);
    const said = await status(page);
    const canvas = await page.$eval("#canvas", (c) => ({width: c.width, height: c.height}));
    check(page.problems.length === 0, `record: ${page.problems.join("; ")}`);
    await page.close();
    log(`Ctrl+R: ${name}, ${bytes.length} bytes; "${said}"`);
    check(/^gimbal-lab-\d{8}-\d{6}\.gif$/.test(name),
          `Ctrl+R downloaded ${name}, not gimbal-lab-YYYYMMDD-HHMMSS.gif`);
    check(said === `downloaded the animation as ${name}`, `after Ctrl+R gimbalLab.status is "${said}"`);
    const file = path.join(folder, "recorded.gif");
    fs.writeFileSync(file, bytes);
    const read = "from PIL import Image; import json, sys; im = Image.open(sys.argv[1]); " +
                 "print(json.dumps([im.n_frames, im.width, im.height, im.info.get('loop')]))";
    const [frames, width, height, loop] =
        JSON.parse(execFileSync("/usr/bin/python3", ["-c", read, file]).toString());
    check(frames === 26 && width === canvas.width && height === canvas.height && loop === 0,
          `the recorded GIF has ${frames} frames of ${width}×${height} (loop ${loop}); ` +
          `expected 26 of ${canvas.width}×${canvas.height}, looping`);
  }
}
