// Touch, as a phone or tablet gives it: the page (index.html) turns one finger into the left
// mouse button and two into the right button's drag, their spreading into the wheel. One
// finger drags the elevation slider, orbits the scene and takes the gun's aim point to aim;
// spreading two fingers zooms in.
// The fingers go to a page with touch emulated, through the browser's protocol (touchScreen).
import {BROWSERS, VIEWPORT, dismissHint, openPage, pageState, pageWidgets, screenshot,
        sendInput, settle} from "../browser.mjs";
import {panelRight} from "../images.mjs";
import {jsonDifference} from "../json.mjs";

const STEPS = 6;  // touch moves per gesture

const distance = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

// The page's touch screen over `protocol` (the browser's BROWSERS entry's): {down(points),
// move(points), up()}, `points` [{id, x, y}] of every finger (CSS pixels), each event
// followed by the app's frames.
//  - Chromium: the DevTools protocol's Input.dispatchTouchEvent, all fingers in each event
//    as a touch screen reports them (puppeteer's touchscreen sends one finger an event): a
//    touchMove lists every finger down; the touchEnd none (it lifts them all).
//  - Firefox: WebDriver BiDi's touch pointers, one per finger, through puppeteer's
//    touchscreen: a gesture's step is one touchmove per finger.
export async function touchScreen(page, protocol) {
  if (protocol === "cdp") {
    const cdp = await page.createCDPSession();
    const send = (type, touchPoints) => sendInput(
        page, () => cdp.send("Input.dispatchTouchEvent", {type, touchPoints}));
    return {down: (points) => send("touchStart", points),
            move: (points) => send("touchMove", points), up: () => send("touchEnd", [])};
  }
  let fingers = [];  // puppeteer's handles, by id
  return {
    async down(points) {
      for (const {id, x, y} of points) {
        await sendInput(page, async () => {
          fingers[id] = await page.touchscreen.touchStart(x, y);
        });
      }
    },
    async move(points) {
      for (const {id, x, y} of points) await sendInput(page, () => fingers[id].move(x, y));
    },
    async up() {
      for (const finger of fingers) await sendInput(page, () => finger.end());
      fingers = [];
    },
  };
}

// Fingers put down at `from` ([[x, y], ...], CSS pixels; finger i has id i), moved in
// STEPS steps to `to` and lifted there.
export async function gesture(page, screen, from, to) {
  const at = (k) => from.map(([x, y], id) => ({id, x: x + (to[id][0] - x) * k,
                                               y: y + (to[id][1] - y) * k}));
  await screen.down(at(0));
  for (let step = 1; step <= STEPS; ++step) await screen.move(at(step / STEPS));
  await screen.up();
  await settle(page);
}

export default async function touch({browser, browserName, siteUrl, check, log}) {
  // hasTouch: touch events and (in Chromium) navigator.maxTouchPoints; isMobile would also
  // change the viewport's meta handling, which a tablet's desktop-like page does not need.
  const page = await openPage(browser, `${siteUrl}index.html#preset=gunner-25`,
                              {viewport: {...VIEWPORT, hasTouch: true, isMobile: false}});
  await settle(page);
  await dismissHint(page);
  const screen = await touchScreen(page, BROWSERS[browserName].protocol);
  const coarse = await page.evaluate(() => matchMedia("(pointer: coarse)").matches);
  const r = (await pageWidgets(page)).elevation;
  if (!r) throw new Error("the gunner panel published no 'elevation' widget");
  // With (pointer: coarse) the app starts at font scale 1.5: its rects are half as large
  // again as the mouse page's 26 px. Chromium's touch emulation has it, Firefox's not.
  log(`(pointer: coarse) ${coarse ? "matches" : "does not match"}; elevation slider ` +
      `${r.width}×${r.height} px`);

  // One finger on the slider's grab at 25° (the slider runs from −90° to 90°), dragged past
  // its right end.
  const before = await pageState(page);
  const y = r.y + r.height / 2;
  await gesture(page, screen, [[r.x + r.width * (25 + 90) / 180, y]], [[r.x + r.width + 40, y]]);
  const slid = await pageState(page);
  log(`slider: elevation ${before.gunner.elevation}° → ${slid.gunner.elevation}°`);
  check(Math.abs(slid.gunner.elevation - 90) < 1,
        `after a finger dragged the elevation slider past its right end the elevation is ` +
        `${slid.gunner.elevation}°, not 90°`);
  const still = jsonDifference(before.camera, slid.camera, 1e-9, "camera");
  check(still === null, `dragging the slider moved the camera: ${still}`);

  // One finger across the middle of the scene orbits: the camera leaves "auto" for a free
  // camera, {eye, target, up, fov}.
  const shot = await screenshot(page);
  const [cx, cy] = [(panelRight(shot) + shot.width) / 2, shot.height / 2];
  const orbit = async () => {
    await gesture(page, screen, [[cx - 60, cy - 40]], [[cx + 60, cy]]);
    return (await pageState(page)).camera;
  };
  const orbited = (camera) => jsonDifference(slid.camera, camera) !== null;
  let camera = await orbit();
  log(`orbit: camera ${JSON.stringify(slid.camera)} → ${JSON.stringify(camera)}`);
  check(orbited(camera), "the first drag of a finger across the scene (after one on the " +
                         `panel) left the camera at ${JSON.stringify(camera)}`);
  if (!orbited(camera)) {  // the pinch needs a free camera to measure: one more drag
    camera = await orbit();
    log(`orbit again: camera → ${JSON.stringify(camera)}`);
  }
  const free = check(Array.isArray(camera?.eye) && Array.isArray(camera?.target),
                     "two drags of a finger across the scene left the camera at " +
                     JSON.stringify(camera));

  // Two fingers 80 px apart spread to 400 px: the wheel's zoom, the eye nearer its target.
  if (free) {
    await gesture(page, screen, [[cx - 40, cy], [cx + 40, cy]], [[cx - 200, cy], [cx + 200, cy]]);
    const pinched = (await pageState(page)).camera;
    const [far, near] = [distance(camera.eye, camera.target),
                         distance(pinched.eye, pinched.target)];
    log(`pinch out: eye to target ${far.toFixed(2)} → ${near.toFixed(2)}`);
    check(near < far, `spreading two fingers moved the eye from ${far.toFixed(2)} to ` +
                      `${near.toFixed(2)} from its target: it zoomed out`);
  }
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
  await aimByFinger({browser, browserName, siteUrl, check, log});
}

// One finger on the aim point, dragged up the screen: the gun rises after it (Lab::grab
// through the same input code as the window's mouse), and the camera holds still. The camera
// looks straight at the aim point, so it is at the scene's centre; it faces the camera, so
// up the screen is up the sky (about 13° for 120 px here, with some azimuth).
async function aimByFinger({browser, browserName, siteUrl, check, log}) {
  const d = [-0.6409, 0.6409, 0.4226];  // the line of sight at azimuth 135°, elevation 25°
  const aim = [9 * d[0], 9 * d[1], 40 + 9 * d[2]];  // the sky's radius, the pivot's height
  const camera = {eye: [-20.4, 1.78, 54.3], target: aim, up: [0, 0, 1], fov: 40};
  const state = {scene: "gunner", camera,
                 gunner: {azimuth: 135, elevation: 25, target: {show: false}}};
  const page = await openPage(
      browser, `${siteUrl}index.html#state=${Buffer.from(JSON.stringify(state)).toString("base64url")}`,
      {viewport: {...VIEWPORT, hasTouch: true, isMobile: false}});
  await settle(page);
  await dismissHint(page);
  const screen = await touchScreen(page, BROWSERS[browserName].protocol);
  const shot = await screenshot(page);
  const [cx, cy] = [(panelRight(shot) + shot.width) / 2, shot.height / 2];
  const before = await pageState(page);
  await gesture(page, screen, [[cx, cy]], [[cx, cy - 120]]);
  const after = await pageState(page);
  log(`aim point dragged up 120 px: elevation ${before.gunner.elevation}° → ` +
      `${after.gunner.elevation.toFixed(1)}°, azimuth ${after.gunner.azimuth.toFixed(1)}°`);
  check(after.gunner.elevation > before.gunner.elevation + 5,
        `a finger dragging the aim point 120 px up the screen left the elevation at ` +
        `${after.gunner.elevation}° (from ${before.gunner.elevation}°)`);
  const still = jsonDifference(before.camera, after.camera, 1e-4, "camera");
  check(still === null, `dragging the aim point moved the camera: ${still}`);
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
}
