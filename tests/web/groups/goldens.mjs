// Each golden image, screenshots/NAME.png, against the page at #preset=NAME: the web build
// draws what the desktop's `gimbal-lab snapshot` draws, within golden.mjs's tolerance.
// And the tolerance tells scenes apart: each page must be rejected by another golden (the
// previous one in name order, mostly a sibling preset of the same scene: gunner-80's page
// against gunner-25).
import fs from "node:fs";
import path from "node:path";

import {openScene, pageWidgets, screenshot} from "../browser.mjs";
import {judge} from "../golden.mjs";
import {readPng, writePng} from "../images.mjs";

// The panel's widget row height (ImGui's frame height): the height of its slider rects.
export async function rowHeight(page) {
  const heights = Object.values(await pageWidgets(page)).map((r) => r.height);
  if (!heights.length) throw new Error("the page published no widget rects");
  return Math.min(...heights);
}

// Writes NAME-actual.png and NAME-diff.png into `out`; returns the line that names them.
export function writeEvidence(out, name, actual, diff) {
  const files = [[`${name}-actual.png`, actual], [`${name}-diff.png`, diff]];
  for (const [file, image] of files) if (image) writePng(path.join(out, file), image);
  return `wrote ${files.filter(([, image]) => image).map(([file]) => path.join(out, file))
                        .join(", ")}`;
}

export default async function goldens({browser, siteUrl, goldens, out, check, log}) {
  const names = fs.readdirSync(goldens).filter((f) => f.endsWith(".png"))
                  .map((f) => f.slice(0, -4)).sort();
  check(names.length > 0, `no golden images (*.png) in ${goldens}`);
  const golden = (name) => readPng(path.join(goldens, `${name}.png`));
  for (const [index, name] of names.entries()) {
    const page = await openScene(browser, siteUrl, `preset=${name}`);
    const actual = await screenshot(page);
    const height = await rowHeight(page);
    check(page.problems.length === 0, `${name}: ${page.problems.join("; ")}`);
    await page.close();

    const verdict = judge(actual, golden(name), height);
    log(`${name}: ${verdict.summary}`);
    check(verdict.pass, () => `${name} does not match its golden: ${verdict.summary}; ` +
                              writeEvidence(out, name, actual, verdict.result.diff));
    if (names.length > 1) {
      const other = names[(index + names.length - 1) % names.length];
      const wrong = judge(actual, golden(other), height);
      check(!wrong.pixelsPass, `the tolerance accepts ${name}'s page as the ${other} golden ` +
                               `(${wrong.summary}): it would not catch a wrong scene`);
    }
  }
}
