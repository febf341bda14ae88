// The browser tests of the web build:
//   node tests/web/run.mjs --site DIR --goldens DIR --out DIR [--only GROUP]
//                          [--browser chromium|firefox] [--shared FILE]
// serves DIR (build-web/site) on 127.0.0.1, drives Debian's Chromium (or Firefox) at it and
// runs the test groups (all, or the one --only names: CTest registers each, in each browser,
// as its own test). It launches the browser, or with --shared connects to the one that
// shared_browser.mjs started and wrote FILE for, and closes the pages it opened there.
// Prints one line per failed check and a PASS/FAIL line per group; exits 0 when all pass,
// 1 when a check failed, 2 on a bad command line.
import fs from "node:fs";
import path from "node:path";
import {parseArgs} from "node:util";

import {BROWSERS, connectBrowser, launchBrowser} from "./browser.mjs";
import corrupt from "./groups/corrupt.mjs";
import dpr from "./groups/dpr.mjs";
import files from "./groups/files.mjs";
import goldens from "./groups/goldens.mjs";
import input from "./groups/input.mjs";
import lessons from "./groups/lessons.mjs";
import link from "./groups/link.mjs";
import nowebgl from "./groups/nowebgl.mjs";
import portrait from "./groups/portrait.mjs";
import singlefile from "./groups/singlefile.mjs";
import speech from "./groups/speech.mjs";
import timing from "./groups/timing.mjs";
import touch from "./groups/touch.mjs";
import {startServer} from "./server.mjs";

// timing first: its page is then the fresh browser's first, as a first visit would be.
const GROUPS = {timing, goldens, input, link, corrupt, files, lessons, singlefile, touch, dpr,
                nowebgl, portrait, speech};
// Lesson files a teacher would put beside the page, for the lessons group's #lessons= link.
const TEST_LESSONS = path.join(path.dirname(new URL(import.meta.url).pathname), "../labs/lessons");
const USAGE = "usage: node tests/web/run.mjs --site DIR --goldens DIR --out DIR " +
              `[--only ${Object.keys(GROUPS).join("|")}] ` +
              `[--browser ${Object.keys(BROWSERS).join("|")}] [--shared FILE]`;

function commandLine() {
  let values;
  try {
    ({values} = parseArgs({options: {site: {type: "string"}, goldens: {type: "string"},
                                     out: {type: "string"}, only: {type: "string"},
                                     browser: {type: "string", default: "chromium"},
                                     shared: {type: "string"}}}));
  } catch (error) {
    return {error: error.message};
  }
  for (const name of ["site", "goldens", "out"]) {
    if (!values[name]) return {error: `--${name} is missing`};
  }
  for (const name of ["site", "goldens"]) {
    if (!fs.statSync(values[name], {throwIfNoEntry: false})?.isDirectory()) {
      return {error: `--${name} ${values[name]}: not a directory`};
    }
  }
  if (!fs.existsSync(path.join(values.site, "index.html"))) {
    return {error: `--site ${values.site}: no index.html in it`};
  }
  if (!BROWSERS[values.browser]) return {error: `--browser ${values.browser}: no such browser`};
  if (values.only && !GROUPS[values.only]) return {error: `--only ${values.only}: no such group`};
  if (values.shared && !fs.existsSync(values.shared)) {
    return {error: `--shared ${values.shared}: no such file (shared_browser.mjs start writes it)`};
  }
  return {options: values};
}

// The browser the groups drive: {browser, close()}. A shared one is left running, without
// the pages this run opened in it.
async function openBrowser(options) {
  if (!options.shared) return launchBrowser(options.browser);
  const browser = await connectBrowser(JSON.parse(fs.readFileSync(options.shared, "utf8")));
  const before = new Set(await browser.pages());
  return {
    browser,
    async close() {
      for (const page of await browser.pages()) if (!before.has(page)) await page.close();
      await browser.disconnect();
    },
  };
}

// What a group gets: the browser and its name (a key of BROWSERS), the site's URL, the
// folders, and check(ok, reason), which prints and records `reason` when `ok` is false and
// returns `ok`. `reason` may be a function, called only on failure (when it writes the
// failure's images).
async function runGroup(name, context) {
  const failures = [];
  const check = (ok, reason) => {
    if (!ok) {
      const text = typeof reason === "function" ? reason() : reason;
      failures.push(text);
      console.log(`FAIL ${name}: ${text}`);
    }
    return ok;
  };
  const start = Date.now();
  try {
    await GROUPS[name]({...context, check, log: (line) => console.log(`  ${name}: ${line}`)});
  } catch (error) {  // the page did not load, a wait timed out, ...
    check(false, `stopped: ${error.message.split("\n")[0]}`);
  }
  const seconds = ((Date.now() - start) / 1000).toFixed(1);
  console.log(failures.length ? `FAIL ${name} (${seconds} s): ${failures.length} failed check(s)`
                              : `PASS ${name} (${seconds} s)`);
  return failures.length === 0;
}

async function main() {
  const {options, error} = commandLine();
  if (error) {
    console.error(`${error}\n${USAGE}`);
    return 2;
  }
  fs.mkdirSync(options.out, {recursive: true});
  const server = await startServer(options.site, {"/test-lessons/": TEST_LESSONS});
  let launched;
  try {
    launched = await openBrowser(options);
    const context = {browser: launched.browser, browserName: options.browser,
                     siteUrl: server.url, site: path.resolve(options.site),
                     goldens: path.resolve(options.goldens), out: path.resolve(options.out)};
    let passed = true;
    for (const name of options.only ? [options.only] : Object.keys(GROUPS)) {
      passed = (await runGroup(name, context)) && passed;
    }
    return passed ? 0 : 1;
  } finally {
    await launched?.close();
    await server.close();
  }
}

main().then((code) => { process.exitCode = code; }, (error) => {
  console.error(`FAIL: ${error.message}`);  // the server or the browser did not start
  process.exitCode = 1;
});
