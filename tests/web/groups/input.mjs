// Real input through the browser: dragging the gunner's elevation slider moves the gun and
// the DOF readout (as tests/window/window_test.cpp does with xdotool on the desktop), the
// key that snaps the elevation to 90° gives the gunner-90 golden, and a wheel notch zooms
// as on the desktop.
import path from "node:path";

import {openScene, pageState, pageWidgets, pressAndSettle, screenshot, sendInput,
        settle} from "../browser.mjs";
import {judge} from "../golden.mjs";
import {jsonDifference} from "../json.mjs";
import {compareImages, readPng} from "../images.mjs";
import {rowHeight, writeEvidence} from "./goldens.mjs";

// ImGui colours of app/ui/widgets.hpp as the page draws them (kGood, kBad).
const GOOD = [89, 230, 102];
const BAD = [255, 77, 64];

// The panel and the scene right of it, at 1280×720 (the panel's right border is x = 519).
const PANEL = {x: 0, y: 0, width: 520, height: 720};
const SCENE = {x: 520, y: 0, width: 760, height: 720};

// How many pixels of `area` are exactly `rgb`, and their bounding box.
function colourBox(image, rgb, area) {
  let count = 0, box = null;
  for (let y = area.y; y < area.y + area.height; ++y) {
    for (let x = area.x; x < area.x + area.width; ++x) {
      const i = (y * image.width + x) * 4;
      if (image.data[i] !== rgb[0] || image.data[i + 1] !== rgb[1] ||
          image.data[i + 2] !== rgb[2]) {
        continue;
      }
      count += 1;
      box ??= {x0: x, y0: y, x1: x, y1: y};
      [box.x0, box.x1] = [Math.min(box.x0, x), Math.max(box.x1, x)];
      [box.y0, box.y1] = [Math.min(box.y0, y), Math.max(box.y1, y)];
    }
  }
  return {count, box};
}

async function dragElevationToItsEnd(page) {
  const r = (await pageWidgets(page)).elevation;
  if (!r) throw new Error("the gunner panel published no 'elevation' widget");
  // Press on the slider's grab at 25° (the slider runs from −90° to 90°), move a little,
  // then past its right end (where it clamps at 90°), release, and leave the panel.
  const y = r.y + r.height / 2;
  const x0 = r.x + r.width * (25 + 90) / 180;
  await sendInput(page, () => page.mouse.move(x0, y));
  await sendInput(page, () => page.mouse.down());
  for (const x of [x0 + 30, r.x + r.width + 40]) {
    await sendInput(page, () => page.mouse.move(x, y, {steps: 5}));
  }
  await sendInput(page, () => page.mouse.up());
  await page.mouse.move(1279, 719);
  await settle(page);
}

// The camera's distance from its target; the automatic camera ("auto") has none in the state.
const cameraDistance = (state) => typeof state.camera === "object"
    ? Math.hypot(...state.camera.eye.map((e, i) => e - state.camera.target[i]))
    : null;

// One notch of a mouse wheel is 100 CSS pixels of deltaY in Chromium, negative away from the
// user (puppeteer's wheel sends Firefox pixels too). The app zooms 10% a notch
// (app/window/camera_control.cpp), in towards the target when the wheel turns away, as GLFW
// gives it on the desktop; Emscripten 3.1.6's GLFW once passed the pixels with the browser's
// sign, and one notch went to the limit, the wrong way.
async function wheelZoomsANotch(browser, siteUrl, check, log) {
  const page = await openScene(browser, siteUrl, "preset=gunner-80");
  await sendInput(page, () => page.mouse.move(SCENE.x + SCENE.width / 2, SCENE.height / 2));
  await sendInput(page, () => page.mouse.wheel({deltaY: -100}));
  await settle(page);
  const away = cameraDistance(await pageState(page));
  await sendInput(page, () => page.mouse.wheel({deltaY: 100}));
  await sendInput(page, () => page.mouse.wheel({deltaY: 100}));
  await settle(page);
  const back = cameraDistance(await pageState(page));
  log(`wheel: one notch away → distance ${away?.toFixed(2)}, two back → ${back?.toFixed(2)}`);
  // Two notches back after one in: the distances' ratio is 0.9⁻² (0.9² if the wheel ran the
  // wrong way; far off if a notch went to the limit).
  check(away !== null && back !== null && Math.abs(back / away - 1 / 0.81) < 1e-3,
        `a notch away then two back gave distances ${away} and ${back}: not 10% a notch`);
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();
}

export default async function input({browser, siteUrl, goldens, out, check, log}) {
  await wheelZoomsANotch(browser, siteUrl, check, log);

  const page = await openScene(browser, siteUrl, "preset=gunner-25");
  const before = await screenshot(page);
  const elevationBefore = (await pageState(page)).gunner.elevation;
  await dragElevationToItsEnd(page);
  const after = await screenshot(page);
  const elevation = (await pageState(page)).gunner.elevation;
  log(`drag: elevation ${elevationBefore}° → ${elevation}°`);
  check(elevationBefore === 25, `gunner-25 opened at elevation ${elevationBefore}°, not 25°`);
  check(Math.abs(elevation - 90) < 1, `after dragging the elevation slider past its right ` +
                                      `end the elevation is ${elevation}°, not 90°`);

  const scene = compareImages(after, before, {threshold: 32, region: SCENE});
  log(`drag: ${scene.over} scene pixels changed`);
  check(scene.over > 10000, () => `the drag changed only ${scene.over} pixels of the scene ` +
                            `(the gun swinging up changes over 10 000); ` +
                            writeEvidence(out, "input-drag", after, scene.diff));

  // The "Effective DOF" readout, a big green 2 at 25°, is the panel's only kGood text: its
  // box (a little larger) is the region that must turn into a red 1 at 90°.
  const green = colourBox(before, GOOD, PANEL);
  if (check(green.count > 50, `no green DOF readout (${green.count} px of kGood) in the ` +
                              "panel at 25°")) {
    const {x0, y0, x1, y1} = green.box;
    const region = {x: x0 - 4, y: y0 - 4, width: x1 - x0 + 9, height: y1 - y0 + 9};
    const readout = compareImages(after, before, {threshold: 32, region});
    const red = colourBox(after, BAD, region).count;
    const stillGreen = colourBox(after, GOOD, region).count;
    log(`drag: DOF readout at (${region.x}, ${region.y}) ${region.width}×${region.height}: ` +
        `${readout.over} px changed, ${red} px red, ${stillGreen} px green`);
    check(readout.over > 20 && red > 50 && stillGreen === 0,
          () => `the DOF readout did not turn from a green 2 into a red 1: ${readout.over} px ` +
          `changed, ${red} red, ${stillGreen} green; ` +
          writeEvidence(out, "input-dof", after, readout.diff));
  }
  check(page.problems.length === 0, page.problems.join("; "));
  await page.close();

  // Key 3 snaps the elevation to the gunner's fourth snap, 90° (app/window/key_bindings.cpp:
  // GLFW_KEY_0..4 → Snap0..4; the gunner's snaps are 0°, 25°, 80°, 90°). At gunner-25 it
  // sets the elevation alone: the enemy plane stays at gunner-25's 25° (gunner-90 has it at
  // 90°) and the auto camera frames the two planes, so only the panel is gunner-90's.
  const fromPreset = await openScene(browser, siteUrl, "preset=gunner-25");
  await pressAndSettle(fromPreset, "3");
  await snappedTo90(fromPreset, "gunner-25 + key 3", PANEL);

  // From gunner-90's own state with the elevation at 25°, key 3 gives gunner-90 whole: its
  // state and its golden image.
  const preset = await openScene(browser, siteUrl, "preset=gunner-90");
  const gunner90 = await pageState(preset);
  await preset.close();
  const at25 = {...gunner90, gunner: {...gunner90.gunner, elevation: 25}};
  const fromState = await openScene(
      browser, siteUrl, `state=${Buffer.from(JSON.stringify(at25)).toString("base64url")}`);
  check((await pageState(fromState)).gunner.elevation === 25,
        "gunner-90's state with elevation 25° did not open at 25°");
  await pressAndSettle(fromState, "3");
  const difference = jsonDifference(gunner90, await pageState(fromState));
  check(difference === null, `gunner-90 at 25° + key 3 is not gunner-90's state: ${difference}`);
  await snappedTo90(fromState, "gunner-90 at 25° + key 3");

  // Checks that `page` is at 90° and looks like the gunner-90 golden (in `region`).
  async function snappedTo90(page, what, region) {
    const elevation = (await pageState(page)).gunner.elevation;
    check(elevation === 90, `${what}: the elevation is ${elevation}°, not 90°`);
    const shot = await screenshot(page);
    const verdict = judge(shot, readPng(path.join(goldens, "gunner-90.png")),
                          await rowHeight(page), region);
    log(`${what}: elevation ${elevation}°; ${region ? "panel " : ""}against gunner-90: ` +
        verdict.summary);
    const file = what.replace(/[^a-z0-9]+/gi, "-");
    check(verdict.pass, () => `${what} does not give the gunner-90 golden` +
                              `${region ? "'s panel" : ""}: ${verdict.summary}; ` +
                              writeEvidence(out, `input-${file}`, shot, verdict.result.diff));
    check(page.problems.length === 0, `${what}: ${page.problems.join("; ")}`);
    await page.close();
  }
}
