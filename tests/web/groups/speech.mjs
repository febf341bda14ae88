// The page reads aloud: a live region (aria-live="polite", off the screen) says the scene in
// words once it comes to rest (labs::spokenSummary), and says it again when it changes, for
// a screen reader to follow; the canvas is named for it. F2 gives the keys to the panels.
import {dismissHint, openPage, pressAndSettle, screenshot, settle} from "../browser.mjs";

const spoken = (page) => page.$eval("#spoken", (e) => e.textContent);

export default async function speech({browser, siteUrl, check, log}) {
  const page = await openPage(browser, `${siteUrl}index.html#preset=gunner-25`);
  await settle(page);
  await dismissHint(page);
  const region = await page.$eval("#spoken", (e) => ({live: e.getAttribute("aria-live"),
                                                       width: e.getBoundingClientRect().width}));
  check(region.live === "polite", `#spoken is aria-live="${region.live}", not "polite"`);
  check(region.width <= 1, `#spoken is ${region.width} px wide on the page: it should not show`);
  const label = await page.$eval("#canvas", (c) => c.getAttribute("aria-label"));
  check(Boolean(label), "the canvas has no aria-label");

  const before = await spoken(page);
  log(`at 25°: "${before}"`);
  check(before.startsWith("Gunner's mount: elevation 25.0°") &&
        before.includes("2 effective degrees of freedom"),
        `at elevation 25° the live region says "${before}"`);
  await pressAndSettle(page, "3");  // the fourth snap: elevation 90°
  const after = await spoken(page);
  log(`at 90°: "${after}"`);
  check(after.includes("elevation 90.0°") && after.includes("1 effective degrees of freedom"),
        `at elevation 90° the live region says "${after}"`);
  const tested = await page.evaluate(() => window.gimbalLab.spoken);
  check(tested === after, `gimbalLab.spoken is "${tested}", the region "${after}"`);

  // The panels by keyboard (F2): ↓ goes from control to control with a visible focus (the
  // questions' yellow outline), Space takes the azimuth slider and → moves it.
  const focusPixels = async () => {
    const image = await screenshot(page);
    let n = 0;
    for (let i = 0; i < image.data.length; i += 4) {
      const [r, g, b] = [image.data[i], image.data[i + 1], image.data[i + 2]];
      if (r > 240 && Math.abs(g - 217) < 12 && Math.abs(b - 77) < 20) ++n;
    }
    return n;
  };
  const unfocused = await focusPixels();
  await pressAndSettle(page, "F2");
  for (let i = 0; i < 3; ++i) await pressAndSettle(page, "ArrowDown");
  const focused = await focusPixels();
  log(`focus outline: ${unfocused} pixels before F2, ${focused} on the azimuth slider`);
  check(focused > unfocused + 100, `F2 and ↓ draw no focus (${unfocused} → ${focused} pixels)`);
  for (const key of [" ", "ArrowRight", " "]) await pressAndSettle(page, key);
  const moved = await spoken(page);
  check(moved.includes("azimuth 138.6°"), `→ on the azimuth slider: "${moved}"`);
  await pressAndSettle(page, "Escape");
  await pressAndSettle(page, "ArrowRight");  // the scene's key again: 1°
  const nudged = await spoken(page);
  check(nudged.includes("azimuth 139.6°"), `→ after Esc: "${nudged}"`);
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
}
