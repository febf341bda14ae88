// One browser of each kind for the web groups that CTest runs one after another, instead of
// a launch per group (a Firefox launch with its Xvfb costs some 5 s of CPU, a Chromium one
// with its first page 3.5 s; the groups are CPU-bound on a 2-core machine):
//   node tests/web/shared_browser.mjs start --browser chromium|firefox --state FILE
//   node tests/web/shared_browser.mjs stop --state FILE
// `start` launches the browser in a process of its own that outlives it (the host) and
// returns once FILE names the browser's endpoint; run.mjs --shared FILE connects to it;
// `stop` ends the host, which closes the browser and removes its profile and FILE. CTest
// runs them as the web groups' fixture (tests/web/CMakeLists.txt), one group at a time per
// browser: Firefox's WebDriver BiDi takes one session at a time, and downloads are set
// browser-wide. A host that is never stopped (CTest killed) ends itself after MAX_LIFE_MS.
// Exit status 0, or 1 with one line saying why; 2 on a bad command line.
import {spawn} from "node:child_process";
import fs from "node:fs";
import {parseArgs} from "node:util";

import {BROWSERS, launchBrowser} from "./browser.mjs";

const START_TIMEOUT_MS = 60000;
const STOP_TIMEOUT_MS = 10000;
const MAX_LIFE_MS = 30 * 60 * 1000;  // far longer than all web groups take (about 4 minutes)
const USAGE = "usage: node tests/web/shared_browser.mjs start --browser " +
              `${Object.keys(BROWSERS).join("|")} --state FILE | stop --state FILE`;

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const alive = (pid) => {
  try {
    process.kill(pid, 0);
    return true;
  } catch {
    return false;
  }
};
const readState = (file) => {
  try {
    return JSON.parse(fs.readFileSync(file, "utf8"));
  } catch {
    return null;
  }
};

// Ends the host that `file` names, if it runs; resolves once it has gone.
async function stopHost(file) {
  const state = readState(file);
  if (state && alive(state.host)) {
    process.kill(state.host, "SIGTERM");
    const end = Date.now() + STOP_TIMEOUT_MS;
    while (alive(state.host)) {
      if (Date.now() > end) {
        process.kill(state.host, "SIGKILL");
        break;
      }
      await sleep(50);
    }
  }
  fs.rmSync(file, {force: true});
}

// Starts a host and waits until it has written `file` (or has died).
async function start(browser, file) {
  await stopHost(file);  // one a killed run left behind
  const host = spawn(process.execPath, [new URL(import.meta.url).pathname, "host",
                                        "--browser", browser, "--state", file],
                     {detached: true, stdio: ["ignore", "ignore", "pipe"]});
  let errors = "";
  host.stderr.on("data", (chunk) => { errors += chunk; });
  const end = Date.now() + START_TIMEOUT_MS;
  while (!readState(file)) {
    if (host.exitCode !== null) throw new Error(errors.trim() || `the host exited (${host.exitCode})`);
    if (Date.now() > end) {
      host.kill("SIGKILL");
      throw new Error(`${browser} did not start within ${START_TIMEOUT_MS / 1000} s`);
    }
    await sleep(50);
  }
  host.stderr.destroy();
  host.unref();
  console.log(`${browser} shared: ${readState(file).endpoint}`);
}

// The host: launches the browser, writes {endpoint, protocol, host} to `file` (whole, by a
// rename), leaves it to the groups' connections and waits for SIGTERM, the browser's end or
// MAX_LIFE_MS.
async function host(browser, file) {
  const launched = await launchBrowser(browser);
  const state = {endpoint: launched.browser.wsEndpoint(), protocol: BROWSERS[browser].protocol,
                 host: process.pid};
  const process_ = launched.browser.process();
  await launched.browser.disconnect();  // BiDi: the groups' sessions come one at a time
  let timer;
  await new Promise((resolve) => {
    process.once("SIGTERM", resolve);
    process_.once("exit", resolve);
    timer = setTimeout(resolve, MAX_LIFE_MS);
    fs.writeFileSync(`${file}.tmp`, JSON.stringify(state));
    fs.renameSync(`${file}.tmp`, file);
  });
  clearTimeout(timer);
  // Disconnected, it cannot be asked to quit; its profile is thrown away anyway. (On SIGTERM
  // puppeteer has killed it already.)
  process_.kill("SIGKILL");
  await launched.close();
  if (readState(file)?.host === process.pid) fs.rmSync(file, {force: true});
}

async function main() {
  let positionals, values;
  try {
    ({positionals, values} = parseArgs({allowPositionals: true,
                                        options: {browser: {type: "string"},
                                                  state: {type: "string"}}}));
  } catch (error) {
    console.error(`${error.message}\n${USAGE}`);
    return 2;
  }
  const [command] = positionals;
  const needsBrowser = command === "start" || command === "host";
  if (positionals.length !== 1 || !["start", "stop", "host"].includes(command) ||
      !values.state || (needsBrowser && !BROWSERS[values.browser])) {
    console.error(USAGE);
    return 2;
  }
  if (command === "start") await start(values.browser, values.state);
  else if (command === "host") await host(values.browser, values.state);
  else await stopHost(values.state);
  return 0;
}

main().then((code) => { process.exitCode = code; }, (error) => {
  console.error(`FAIL: ${error.message.split("\n")[0]}`);
  process.exitCode = 1;
});
