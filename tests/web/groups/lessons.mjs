// A teacher's lesson file in the browser (docs/lessons.md): a #lessons= link to a file on the
// page's own site adds its steps and sets the first one up, and "copy link" keeps it; the
// file picker (Ctrl+O) takes a .toml the same way; a file with mistakes changes nothing and
// says where the first is; a file on another site is refused.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

import {chooseFile, focusCanvas, openPage, openScene, pageState, pressAndSettle,
        settle} from "../browser.mjs";

const FILE = "other-languages.toml";  // tests/labs/lessons/, served under /test-lessons/
const ADDED = `added 1 lesson step from ${FILE}`;

const status = (page) => page.evaluate(() => window.gimbalLab.status);
const message = (page) => page.evaluate(() => document.getElementById("message").textContent);

export default async function lessons({browser, siteUrl, check, log}) {
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), "gimbal-lab-lessons-"));
  try {
    await byLink();
    await byPicker();
    await fromAnotherSite();
  } finally {
    fs.rmSync(folder, {recursive: true, force: true});
  }

  async function byLink() {
    const page = await openPage(browser,
                                `${siteUrl}index.html#preset=gunner-25&lessons=test-lessons/${FILE}`);
    await page.waitForFunction(() => /lesson/.test(window.gimbalLab.status ?? ""),
                               {timeout: 10000});
    await settle(page);
    const said = await status(page);
    const state = await pageState(page);
    log(`#lessons=: "${said}"; elevation ${state.gunner.elevation}°`);
    check(said === ADDED, `the #lessons= link: gimbalLab.status is "${said}", not "${ADDED}"`);
    check(state.gunner.elevation === 90,
          `the file's step sets the elevation to 90°; the page shows ${state.gunner.elevation}°`);
    await focusCanvas(page);
    await pressAndSettle(page, "l", "Control");
    const made = await page.evaluate(() => window.gimbalLab.link);
    check(new RegExp(`#state=[A-Za-z0-9_-]+&lessons=test-lessons/${FILE}$`).test(made),
          `copy link dropped the lesson file: ${made}`);
    check(page.problems.length === 0, `#lessons=: ${page.problems.join("; ")}`);
    await page.close();
  }

  async function byPicker() {
    const page = await openScene(browser, siteUrl, "preset=gunner-80");
    const bad = path.join(folder, "bad-lessons.toml");
    fs.writeFileSync(bad, 'chapter = "Mine"\nlab = "gunner"\n\n[[step]]\ntitle = "T"\n' +
                          'question = "At {elevaton:.1f}°?"\nanswer = "A"\n\n[[step]]\n' +
                          'title = "U"\nquestion = "Q"\nanswer = "{elevation:.1q}"\n');
    const refused = await chooseFile(page, bad);
    log(`a bad .toml: "${refused}"`);
    check(refused.startsWith("could not load the lessons from bad-lessons.toml: " +
                             "bad-lessons.toml:6: the question: the gunner lab has no readout " +
                             '"elevaton"') && refused.endsWith("(and 1 more)"),
          `a bad lesson file: gimbalLab.status is "${refused}"`);
    check((await pageState(page)).gunner.elevation === 80, "a bad lesson file changed the state");
    const good = path.join(folder, FILE);
    fs.copyFileSync(path.join(path.dirname(new URL(import.meta.url).pathname),
                              "../../labs/lessons", FILE), good);
    const added = await chooseFile(page, good);
    check(added === ADDED, `the file picker: gimbalLab.status is "${added}", not "${ADDED}"`);
    check((await pageState(page)).gunner.elevation === 90,
          "the picked file's step did not set the elevation to 90°");
    check(page.problems.length === 0, `the file picker: ${page.problems.join("; ")}`);
    await page.close();
  }

  async function fromAnotherSite() {
    const page = await openPage(browser,
                                `${siteUrl}index.html#lessons=http://example.invalid/x.toml`);
    await settle(page);
    const said = await message(page);
    check(said.includes("must be on this site"), `another site's lesson file: "${said}"`);
    check(!(await status(page)).includes("lesson step"), "another site's lesson file was loaded");
    await page.close();
  }
}
