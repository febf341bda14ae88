// The page's downloads (a state file, a screenshot), caught through the DevTools protocol:
// Browser.setDownloadBehavior saves them into a temporary folder, each under its download's
// GUID (allowAndName: no clash with an earlier file of the same name, no half-written file
// under the final name), and its events say when one is complete and what the page named it.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const TIMEOUT_MS = 10000;

// Starts catching the downloads of `browser`'s default context (where browser.newPage()
// opens). Returns {next(), close()}: next(timeoutMs) resolves to the next download that begins after
// the call, once it is complete, as {name, bytes} (the name the page gave it, its contents);
// close() puts the browser's own behaviour back and removes the folder.
export async function catchDownloads(browser) {
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), "gimbal-lab-downloads-"));
  const removeFolder = () => fs.rmSync(folder, {recursive: true, force: true});
  process.once("exit", removeFolder);  // as browser.mjs's profile: nothing left behind
  const session = await browser.target().createCDPSession();
  let waiting = null;  // {resolve, reject, timer, guid, name} of the next() not yet resolved
  const finish = (outcome, value) => {  // outcome: "resolve" or "reject"
    const done = waiting;
    waiting = null;
    clearTimeout(done.timer);
    done[outcome](value);
  };
  session.on("Browser.downloadWillBegin", (event) => {
    if (waiting && !waiting.guid) Object.assign(waiting, {guid: event.guid,
                                                          name: event.suggestedFilename});
  });
  session.on("Browser.downloadProgress", (event) => {
    if (!waiting || event.guid !== waiting.guid) return;
    if (event.state === "completed") {
      finish("resolve", {name: waiting.name,
                         bytes: fs.readFileSync(path.join(folder, event.guid))});
    } else if (event.state === "canceled") {
      finish("reject", new Error(`the download of ${waiting.name} was cancelled`));
    }
  });
  await session.send("Browser.setDownloadBehavior",
                     {behavior: "allowAndName", downloadPath: folder, eventsEnabled: true});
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
      await session.send("Browser.setDownloadBehavior", {behavior: "default"});
      await session.detach();
      removeFolder();
    },
  };
}
