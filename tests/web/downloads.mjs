// The page's downloads (a state file, a screenshot), caught through the browser's protocol
// into a temporary folder, with the name the page gave each and its contents once complete:
//  - Chromium's DevTools protocol: Browser.setDownloadBehavior saves each under its
//    download's GUID (allowAndName: no clash with an earlier file of the same name, no
//    half-written file under the final name); Browser.downloadWillBegin and
//    Browser.downloadProgress say when one begins, what the page named it and when it is
//    complete.
//  - WebDriver BiDi (Firefox): browser.setDownloadBehavior saves each under the page's name;
//    browsingContext.downloadWillBegin says what that is, browsingContext.downloadEnd where
//    the file is once complete. puppeteer 24.43.1 has no API for these (a browser context's
//    downloadBehavior, but no event of a download), so this speaks to the browser's BiDi
//    connection (browser.connection, outside puppeteer's documented API: pinned with it).
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const TIMEOUT_MS = 10000;

// Starts catching the downloads of `browser`'s default context (where browser.newPage()
// opens), over `protocol` (its BROWSERS entry's). Returns {next(), close()}: next(timeoutMs)
// resolves to the next download that begins after the call, once it is complete, as {name,
// bytes} (the name the page gave it, its contents); close() puts the browser's own behaviour
// back and removes the folder.
export async function catchDownloads(browser, protocol) {
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), "gimbal-lab-downloads-"));
  const removeFolder = () => fs.rmSync(folder, {recursive: true, force: true});
  process.once("exit", removeFolder);  // as browser.mjs's profile: nothing left behind
  let waiting = null;  // {resolve, reject, timer, id, name} of the next() not yet resolved
  const finish = (outcome, value) => {  // outcome: "resolve" or "reject"
    const done = waiting;
    waiting = null;
    clearTimeout(done.timer);
    done[outcome](value);
  };
  // What the protocols report: a download `id` began, named `name` by the page; it ended,
  // complete in `file`, or cancelled (file null).
  const began = (id, name) => {
    if (waiting && !waiting.id) Object.assign(waiting, {id, name});
  };
  const ended = (id, file) => {
    if (!waiting || id !== waiting.id) return;
    if (file) finish("resolve", {name: waiting.name, bytes: fs.readFileSync(file)});
    else finish("reject", new Error(`the download of ${waiting.name} was cancelled`));
  };
  const catching = protocol === "webDriverBiDi" ? catchBidiDownloads : catchDevToolsDownloads;
  const stop = await catching(browser, folder, began, ended);
  return {
    next(timeoutMs = TIMEOUT_MS) {
      if (waiting) throw new Error("catchDownloads: one download at a time");
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => finish("reject", new Error(
            `no download within ${timeoutMs / 1000} s`)), timeoutMs);
        waiting = {resolve, reject, timer};
      });
    },
    async close() {
      await stop();
      removeFolder();
    },
  };
}

// Each of these saves the downloads into `folder` and calls began(id, name) and ended(id,
// file or null); resolves to the function that puts the browser's own behaviour back.
async function catchDevToolsDownloads(browser, folder, began, ended) {
  const session = await browser.target().createCDPSession();
  session.on("Browser.downloadWillBegin", (event) => began(event.guid, event.suggestedFilename));
  session.on("Browser.downloadProgress", (event) => {
    if (event.state === "completed") ended(event.guid, path.join(folder, event.guid));
    else if (event.state === "canceled") ended(event.guid, null);
  });
  await session.send("Browser.setDownloadBehavior",
                     {behavior: "allowAndName", downloadPath: folder, eventsEnabled: true});
  return async () => {
    await session.send("Browser.setDownloadBehavior", {behavior: "default"});
    await session.detach();
  };
}

// A BiDi download has no id of its own (its navigation is null for a link's download): its
// URL, a fresh blob: URL per download of the page, is one.
async function catchBidiDownloads(browser, folder, began, ended) {
  const {connection} = browser;
  const onBegin = (event) => began(event.url, event.suggestedFilename);
  const onEnd = (event) => ended(event.url, event.status === "complete" ? event.filepath : null);
  connection.on("browsingContext.downloadWillBegin", onBegin);
  connection.on("browsingContext.downloadEnd", onEnd);
  await connection.send("browser.setDownloadBehavior",
                        {downloadBehavior: {type: "allowed", destinationFolder: folder}});
  return async () => {
    await connection.send("browser.setDownloadBehavior", {downloadBehavior: null});
    connection.off("browsingContext.downloadWillBegin", onBegin);
    connection.off("browsingContext.downloadEnd", onEnd);
  };
}
