// "copy link" (Ctrl+L) makes a link that opens the same scene: the state of a page opened
// at the link equals the state it was made from (numbers within 1e-9).
import {jsonDifference} from "../json.mjs";
import {focusCanvas, openPage, openScene, pageState, pageWidgets, pressAndSettle, sendInput,
        settle} from "../browser.mjs";

export default async function link({browser, siteUrl, check, log}) {
  const page = await openScene(browser, siteUrl, "preset=gunner-80");
  // Change the scene away from its preset: drag the azimuth slider by a third of its grab's
  // travel (a value with many digits, not a preset's round one), and snap the elevation
  // to 25° with key 1.
  const r = (await pageWidgets(page)).azimuth;
  if (!r) throw new Error("the gunner panel published no 'azimuth' widget");
  const y = r.y + r.height / 2;
  await sendInput(page, () => page.mouse.move(r.x + r.width * 0.9, y));
  await sendInput(page, () => page.mouse.down());
  await sendInput(page, () => page.mouse.move(r.x + r.width * 0.37, y, {steps: 8}));
  await sendInput(page, () => page.mouse.up());
  await page.mouse.move(1279, 719);
  await settle(page);
  await focusCanvas(page);
  await pressAndSettle(page, "1");

  await pressAndSettle(page, "l", "Control");
  const made = await page.evaluate(() => ({link: window.gimbalLab.link, href: location.href}));
  const state = await pageState(page);
  log(`azimuth ${state.gunner.azimuth}°, elevation ${state.gunner.elevation}°; link ` +
      `${made.link.length} characters: ${made.link.slice(0, 80)}…`);
  check(state.gunner.azimuth !== 135, "dragging the azimuth slider left the azimuth at 135°");
  check(state.gunner.elevation === 25, `key 1 set the elevation to ${state.gunner.elevation}°, ` +
                                       "not 25°");
  check(/#state=[A-Za-z0-9_-]+$/.test(made.link),
        `Ctrl+L made no #state= link: gimbalLab.link is "${made.link}"`);
  check(made.href === made.link, `the address is ${made.href}, not the link made`);
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
  if (!made.link) return;

  const linked = await openPage(browser, made.link);
  await settle(linked);
  const difference = jsonDifference(state, await pageState(linked));
  check(difference === null, `the link opens another state: ${difference}`);
  const message = await linked.$eval("#message", (box) => box.textContent);
  check(message === "", `the link's page shows a message: ${message}`);
  check(linked.problems.length === 0, linked.problems.join("; "));
  await linked.close();
}
