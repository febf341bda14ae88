// Debian's Chromium and Firefox (never downloaded ones) driven through puppeteer-core, and
// what the tests need of a Gimbal Lab page: wait until it has drawn and gone idle, send input
// and wait for the frames that show it, dismiss the first-start hint, take a screenshot as
// pixels, read the page's test contract (window.gimbalLab: frames, widgets, state(), link,
// status; see build-web/site/index.html).
import {spawn} from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import puppeteer from "puppeteer-core";

import {decodePng} from "./images.mjs";

// The golden images' size (gimbal-lab snapshot's default) and scale: canvas pixels =
// CSS pixels, so widget rects and mouse coordinates are the same numbers.
export const VIEWPORT = {width: 1280, height: 720, deviceScaleFactor: 1};

// No GPU here: each browser's WebGL2 is a software renderer. Each is launched headless, with
// a fresh profile. Which browser is which:
//  - chromium: over the DevTools protocol; WebGL2 through SwiftShader (ANGLE's software
//    Vulkan). puppeteer adds --headless=new and its automation defaults (among them
//    --force-color-profile=srgb, so the screenshot's bytes are the canvas's bytes).
//  - firefox: over WebDriver BiDi; WebGL2 through Mesa's llvmpipe on EGL's surfaceless
//    display. Firefox decides at start-up whether it has GL by probing an X display
//    (toolkit/xre/glxtest), even when headless; without one it has no WebGL at all
//    ("Exhausted GL driver options", webgl.force-enabled or not). So it gets an Xvfb of its
//    own as its DISPLAY (`needsX`), on which it draws nothing. puppeteer's own Firefox prefs
//    (no updates, no first-run pages, ...) are all it needs besides.
// `protocol` is puppeteer's name of the protocol; `options(webgl)` are the rest of
// puppeteer.launch's options, with WebGL turned off when `webgl` is false (the nowebgl
// group's browser).
export const BROWSERS = {
  chromium: {
    executablePath: "/usr/bin/chromium",
    protocol: "cdp",
    options: (webgl) => ({args: [
      "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      ...(webgl ? [] : ["--disable-3d-apis"])]}),
  },
  firefox: {
    executablePath: "/usr/bin/firefox-esr",
    protocol: "webDriverBiDi",
    needsX: true,
    options: (webgl) => ({browser: "firefox",
                          extraPrefsFirefox: webgl ? {} : {"webgl.disabled": true}}),
  },
};

// The app draws a few frames after each event and then none while idle: it has settled once
// it says it is idle (gimbalLab.idle()) and its frame count has not moved, at this many
// animation frames in a row. Its frames are drawn in the browser's animation frames, so an
// event that came in meanwhile has shown itself by then.
const QUIET_FRAMES = 3;
const LOAD_TIMEOUT_MS = 60000;  // a software renderer compiling the shaders on a busy 2-core box

// Launches `name` (a key of BROWSERS); resolves to {browser, close()}.
export async function launchBrowser(name, {webgl = true} = {}) {
  const {executablePath, protocol, needsX, options} = BROWSERS[name];
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), `gimbal-lab-${name}-`));
  let display = null;
  const cleanUp = () => {
    display?.stop();
    fs.rmSync(userDataDir, {recursive: true, force: true});
  };
  let browser;
  try {
    const launch = {executablePath, protocol, headless: true, userDataDir,
                    defaultViewport: VIEWPORT, ...options(webgl)};
    if (needsX) {
      display = await startXvfb();
      // That display only: under a desktop's Wayland compositor the probe would find its GPU.
      const {WAYLAND_DISPLAY, ...env} = process.env;
      launch.env = {...env, DISPLAY: display.name};
    }
    browser = await puppeteer.launch(launch);
  } catch (error) {
    cleanUp();
    throw error;
  }
  // A test killed mid-run (Ctrl+C, CTest's timeout) still leaves no profile (nor X server)
  // behind; puppeteer itself kills the browser on those signals.
  process.once("exit", cleanUp);
  return {
    browser,
    async close() {
      await browser.close().catch(() => browser.process()?.kill("SIGKILL"));
      cleanUp();
    },
  };
}

// Connects to a browser that tests/web/shared_browser.mjs launched, given what it wrote:
// {endpoint, protocol}. Resolves to the browser, with VIEWPORT as its pages' viewport.
export function connectBrowser({endpoint, protocol}) {
  return puppeteer.connect({browserWSEndpoint: endpoint, protocol, defaultViewport: VIEWPORT});
}

// An Xvfb on a display number it picks itself (-displayfd: the lowest free one, clear of the
// x11 tests' fixed ones and of another run's); resolves to {name (":N"), stop()}. Depth 24:
// the probe passes no other.
async function startXvfb() {
  const xvfb = spawn("/usr/bin/Xvfb", ["-displayfd", "3", "-screen", "0", "1280x720x24"],
                     {stdio: ["ignore", "ignore", "ignore", "pipe"]});
  const number = await new Promise((resolve, reject) => {
    let text = "";
    xvfb.stdio[3].on("data", (chunk) => {
      text += chunk;
      if (text.endsWith("\n")) resolve(text.trim());
    });
    xvfb.once("error", reject);
    xvfb.once("exit", (code) => reject(new Error(`Xvfb exited (${code}) before it started`)));
  });
  return {name: `:${number}`, stop: () => xvfb.kill()};
}

// Runs in the page before its scripts: notes the app's frame count when an input event
// reaches the page, before the app's own listeners see it (for sendInput).
function noteInputFrames() {
  for (const type of ["keydown", "mousedown", "mousemove", "mouseup", "wheel", "touchstart",
                      "touchmove", "touchend"]) {
    window.addEventListener(type, () => { window.inputAtFrame = window.gimbalLab.frames; },
                            {capture: true, passive: true});
  }
}

// A new tab at `url`, loaded, with the page's errors collected (page.problems) so that a
// test can tell a broken page from a failed check. `onNewDocument` is a function to run in
// the page before its own scripts; `viewport` is puppeteer's (default VIEWPORT).
export async function loadPage(browser, url, {onNewDocument, viewport = VIEWPORT} = {}) {
  const page = await browser.newPage();
  await page.evaluateOnNewDocument(noteInputFrames);
  if (onNewDocument) await page.evaluateOnNewDocument(onNewDocument);
  await page.setViewport(viewport);
  page.problems = [];
  // An uncaught exception (Emscripten's abort among them) or a file that did not load:
  // the app will never draw, no need to wait for it.
  const fatal = (problem) => {
    page.problems.push(problem);
    page.broken = true;
  };
  page.on("pageerror", (error) => fatal(`page error: ${error.message}`));
  page.on("console", (message) => {
    if (message.type() === "error") page.problems.push(`console error: ${message.text()}`);
  });
  page.on("requestfailed", (request) => fatal(
      `request failed: ${request.url()} (${request.failure()?.errorText})`));
  page.on("response", (response) => {
    if (response.status() >= 400) fatal(`HTTP ${response.status()}: ${response.url()}`);
  });
  await page.goto(url, {waitUntil: "load"});
  return page;
}

// loadPage, resolved once the app has drawn its first frame.
export async function openPage(browser, url, options) {
  const page = await loadPage(browser, url, options);
  await waitForFirstFrame(page);
  return page;
}

async function waitForFirstFrame(page) {
  const end = Date.now() + LOAD_TIMEOUT_MS;
  while (!(await page.evaluate(() => window.gimbalLab?.frames >= 1))) {
    if (page.broken) throw new Error(`the page broke: ${page.problems.join("; ")}`);
    if (Date.now() > end) {
      throw new Error(`no frame drawn within ${LOAD_TIMEOUT_MS / 1000} s` +
                      (page.problems.length ? ` (${page.problems.join("; ")})` : ""));
    }
    await sleep(50);
  }
}

const frames = (page) => page.evaluate(() => window.gimbalLab.frames);
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Waits, in the page, until the app is idle and its frame count has stood still for
// QUIET_FRAMES animation frames; returns the count.
export async function settle(page, timeoutMs = 30000) {
  const count = await page.evaluate((quietFrames, timeout) => new Promise((resolve) => {
    const end = performance.now() + timeout;
    let last = window.gimbalLab.frames, quiet = 0;
    const look = () => {
      const now = window.gimbalLab.frames;
      quiet = now === last && window.gimbalLab.idle() ? quiet + 1 : 0;
      last = now;
      if (quiet >= quietFrames) resolve(now);
      else if (performance.now() > end) resolve(null);
      else requestAnimationFrame(look);
    };
    requestAnimationFrame(look);
  }), QUIET_FRAMES, timeoutMs);
  if (count === null) throw new Error(`the page kept drawing for ${timeoutMs / 1000} s`);
  return count;
}

// ImGui sees the mouse as it is when a frame starts: after each mouse or touch event a test
// waits for two more frames, so that the app sees every step of a drag. They are counted
// from the frame count at the event, in the page: the app draws three frames after an event,
// and on a busy machine they can all be drawn before a count read afterwards, which would
// then wait for frames that never come. `send` sends the event(s): () => page.mouse.down().
export async function sendInput(page, send, count = 2) {
  await page.evaluate(() => { window.inputAtFrame = undefined; });
  await send();
  await page.waitForFunction((n) => window.inputAtFrame !== undefined &&
                                    window.gimbalLab.frames >= window.inputAtFrame + n,
                              {timeout: 10000}, count);
}

// The app reads keys from the focused canvas.
export async function focusCanvas(page) {
  await page.focus("#canvas");
}

// Shift has no binding: pressing it removes the first-start hint and nothing else. The app
// redraws then, so this waits for the frames count to move before it settles again.
export async function dismissHint(page) {
  await focusCanvas(page);
  await pressAndSettle(page, "Shift");
}

// Presses a key (puppeteer's names: "Shift", "3", ...; `modifier` held around it), waits
// for the app to draw at least one new frame, then to settle.
export async function pressAndSettle(page, key, modifier) {
  const before = await settle(page);
  if (modifier) await page.keyboard.down(modifier);
  await page.keyboard.press(key);
  if (modifier) await page.keyboard.up(modifier);
  await page.waitForFunction((n) => window.gimbalLab.frames > n, {timeout: 10000}, before);
  await settle(page);
}

// A page of the site (index.html, or `file`) opened at `fragment` ("preset=gunner-80"),
// drawn, idle and without the hint: what `gimbal-lab snapshot` draws.
export async function openScene(browser, siteUrl, fragment, file = "index.html") {
  const page = await openPage(browser, `${siteUrl}${file}#${fragment}`);
  await dismissHint(page);  // which settles first
  return page;
}

// The page as pixels: {width, height, data} (RGBA).
export async function screenshot(page) {
  return decodePng(Buffer.from(await page.screenshot({type: "png"})));
}

// Presses Ctrl+O, gives the file picker `file` and waits until the app has said something
// about it (the status is set when the file has been read; before, it asks for a file).
// Resolves to what it said (gimbalLab.status).
export async function chooseFile(page, file) {
  const status = () => page.evaluate(() => window.gimbalLab.status);
  const chooser = page.waitForFileChooser({timeout: 10000});
  await pressAndSettle(page, "o", "Control");
  const asked = await status();
  await (await chooser).accept([file]);
  await page.waitForFunction((text) => window.gimbalLab.status !== text, {timeout: 10000},
                             asked);
  await settle(page);
  return status();
}

export const pageState = (page) => page.evaluate(() => window.gimbalLab.state());
export const pageWidgets = (page) => page.evaluate(() => window.gimbalLab.widgets);
