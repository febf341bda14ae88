// The one-file page, build-web/gimbal-lab.html, opened from a file:// address as from a disk,
// a USB stick or a download: it draws, a #preset= link matches that preset's golden, and a
// #state= link opens its state; and the site's index.html opened the same way says in words
// what to do instead of staying blank.
import fs from "node:fs";
import path from "node:path";

import {loadPage, openScene, pageState, screenshot, settle} from "../browser.mjs";
import {judge} from "../golden.mjs";
import {readPng} from "../images.mjs";
import {rowHeight, writeEvidence} from "./goldens.mjs";

export default async function singlefile({browser, site, goldens, out, check, log}) {
  const single = path.join(site, "..", "gimbal-lab.html");
  if (!check(fs.existsSync(single), `no one-file page at ${single}`)) return;
  log(`gimbal-lab.html: ${(fs.statSync(single).size / 1024).toFixed(0)} KiB`);
  const url = `file://${single}`;

  // openScene takes the site's URL and a fragment: here the page's own URL plays the site's.
  const page = await openScene(browser, url.replace(/gimbal-lab\.html$/, ""),
                               "preset=gunner-80", "gimbal-lab.html");
  const actual = await screenshot(page);
  const verdict = judge(actual, readPng(path.join(goldens, "gunner-80.png")), await rowHeight(page));
  check(page.problems.length === 0, `gimbal-lab.html: ${page.problems.join("; ")}`);
  await page.close();
  log(`gimbal-lab.html#preset=gunner-80: ${verdict.summary}`);
  check(verdict.pass, () => `the one-file page does not match the gunner-80 golden: ` +
                            `${verdict.summary}; ` +
                            writeEvidence(out, "singlefile-gunner-80", actual, verdict.result.diff));

  const state = {scene: "gimbal", gimbal: {sequence: "ZXZ", angles: [10, 20, 30]}};
  const fragment = "state=" + Buffer.from(JSON.stringify(state)).toString("base64url");
  const linked = await openScene(browser, url.replace(/gimbal-lab\.html$/, ""), fragment,
                                 "gimbal-lab.html");
  await settle(linked);
  const opened = await pageState(linked);
  check(opened.scene === "gimbal" && opened.gimbal.sequence === "ZXZ" &&
        JSON.stringify(opened.gimbal.angles) === "[10,20,30]",
        `gimbal-lab.html#state= opened ${JSON.stringify(opened.gimbal)} of ${opened.scene}`);
  check(linked.problems.length === 0, `gimbal-lab.html#state=: ${linked.problems.join("; ")}`);
  await linked.close();

  const plain = await loadPage(browser, `file://${path.join(site, "index.html")}`);
  const seen = await plain.evaluate(() => ({
    text: document.getElementById("fromfile")?.textContent ?? null,
    canvases: document.querySelectorAll("canvas").length,
  }));
  log(`index.html from file://: "${seen.text}"`);
  check(seen.text !== null && seen.text.includes("gimbal-lab.html"),
        `index.html from file:// says nothing of the one-file page: "${seen.text}"`);
  check(seen.canvases === 0, "index.html from file:// still shows a canvas");
  check(plain.problems.length === 0, `index.html from file://: ${plain.problems.join("; ")}`);
  await plain.close();
}
