// A phone held upright (390×844 CSS pixels, two device pixels each, a touch screen): the scene
// on top across the width and the panels below it as a sheet (labs::frameLayout), no panel
// control past the screen's edge; a finger on the sheet's handle drags it taller, and a
// finger on the sheet's background scrolls it.
import {BROWSERS, dismissHint, openPage, pageWidgets, screenshot, settle} from "../browser.mjs";
import {gesture, touchScreen} from "./touch.mjs";

const PHONE = {width: 390, height: 844, deviceScaleFactor: 2, hasTouch: true, isMobile: false};
const SHEET_SHARE = 0.45;  // labs::kDefaultSheetShare

export default async function portrait({browser, browserName, siteUrl, check, log}) {
  const page = await openPage(browser, `${siteUrl}index.html#preset=gunner-25`,
                              {viewport: PHONE});
  await settle(page);
  await dismissHint(page);
  const screen = await touchScreen(page, BROWSERS[browserName].protocol);
  const shot = await screenshot(page);  // CSS pixels × 2
  const canvasHeight = shot.height, canvasWidth = shot.width;
  const sceneBottom = canvasHeight - Math.round(SHEET_SHARE * canvasHeight);
  const widgets = await pageWidgets(page);
  const slider = widgets.elevation;
  if (!slider) throw new Error("the gunner panel published no 'elevation' widget");
  log(`canvas ${canvasWidth}×${canvasHeight}: scene above y = ${sceneBottom}, elevation slider ` +
      `at (${slider.x}, ${slider.y}) ${slider.width}×${slider.height}`);
  check(slider.y > sceneBottom, `the elevation slider (y = ${slider.y}) is not in the sheet ` +
                                `below the scene (y > ${sceneBottom})`);
  // The scene above the sheet: the sky's colours at its top, not the panels' dark grey.
  const at = (x, y) => shot.data.slice(4 * (y * canvasWidth + x), 4 * (y * canvasWidth + x) + 3);
  const [r, g, b] = at(canvasWidth / 2, 10);
  check(b > 120 && b > r, `the top of the screen is (${r}, ${g}, ${b}), not the scene's sky`);
  for (const [name, r] of Object.entries(widgets)) {
    check(r.x >= 0 && r.x + r.width <= canvasWidth,
          `the control '${name}' runs from x = ${r.x} to ${r.x + r.width}, past the ` +
          `${canvasWidth} px screen`);
  }

  // The handle is the sheet's top strip: a finger on it dragged 150 CSS px up makes the sheet
  // taller, and its controls move up with it.
  const handleY = sceneBottom / 2 + 6;  // CSS pixels, inside the strip
  await gesture(page, screen, [[PHONE.width / 2, handleY]], [[PHONE.width / 2, handleY - 150]]);
  const taller = (await pageWidgets(page)).elevation;
  log(`handle dragged 150 px up: elevation slider y ${slider.y} → ${taller.y}`);
  check(slider.y - taller.y > 200 && slider.y - taller.y < 400,
        `after the handle was dragged 150 CSS px (300 px) up the slider moved from ` +
        `y = ${slider.y} to ${taller.y}`);

  // A finger on the sheet's background (its left padding, beside no control) near the foot
  // of the screen, dragged 100 CSS px up, scrolls it: the controls move up by about as much.
  const fromY = PHONE.height - 40;
  await gesture(page, screen, [[3, fromY]], [[3, fromY - 100]]);
  const scrolled = (await pageWidgets(page)).elevation;
  log(`background dragged 100 px up: elevation slider y ${taller.y} → ${scrolled.y}`);
  check(taller.y - scrolled.y > 100,
        `a finger dragged 100 CSS px up on the sheet's background moved the slider from ` +
        `y = ${taller.y} to ${scrolled.y}: it did not scroll`);
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
}
