// When the page's screenshot counts as the desktop's golden image (screenshots/NAME.png,
// `gimbal-lab snapshot` at 1280×720 on llvmpipe with 4× MSAA), and the one-line account
// of how far it is from it.
import {compareImages, findCopyLinkButton} from "./images.mjs";

// Measured on 2026-12-15 (Chromium 156, SwiftShader), over the 14 goldens, with the
// copy-link button left out:
//  - some 67 000 to 213 000 pixels per image differ at all, nearly all by 1 or 2 levels:
//    SwiftShader and llvmpipe round colours and blends differently. Hence a threshold,
//    not exact equality.
//  - Above that, the edges of triangles, lines and glyphs: the two rasterizers place their
//    MSAA samples differently, so an edge pixel's coverage (and colour) can differ by up to
//    160 levels. 77 to 421 pixels per image differ by more than 32 (at most 0.046 % of
//    the image, gunner-25). The limit, 0.1 %, is twice that.
//  - A few of those are the last digits of numbers computed differently in wasm and in the
//    x86-64 build (rates-near-lock's Euler RK4 error 5.054° against 5.056°: RK4 passing
//    0.02° from the singularity amplifies rounding; rates-regular's 4.7e-13 against
//    4.8e-13).
//  - The mean of the per-pixel difference is 0.14 to 0.29 levels; the limit, 0.6, is twice
//    the worst.
// A wrong golden is far outside this: gunner-80's page against the gunner-25 golden differs
// in 96 000 pixels (10 %) by more than 32, mean 15; the closest pair of goldens measured
// (interpolate-near-lock's page against interpolate-regular) in 62 000 pixels, mean 7.9.
export const TOLERANCE = {threshold: 32, maxFraction: 0.001, maxMean: 0.6};

// control-unwinding: the body's box and the translucent box of the desired attitude are
// both turned about z only, so their top faces are coplanar and z-fight. llvmpipe draws
// stripes of the two, SwiftShader the translucent face over all of it: 2 540 pixels
// (0.28 %) differ by more than 32 there, all on that face.
const LOOSER = {"control-unwinding": {maxFraction: 0.005}};

export const toleranceFor = (name) => ({...TOLERANCE, ...LOOSER[name]});

const percent = (fraction) => `${(fraction * 100).toFixed(3)} %`;

// Compares a page's screenshot with the golden `name`, in `region` (default: all of it).
// `rowHeight` is the panel's widget row height (from the page's widget rects), to find the
// copy-link button by. Returns {pass, pixelsPass, summary, result}: `pixelsPass` is the
// tolerance alone, `pass` also needs the copy-link button where the golden's last row of
// buttons is in sight.
export function judge(actual, golden, name, rowHeight, region) {
  const tolerance = toleranceFor(name);
  const button = findCopyLinkButton(actual, golden, rowHeight);
  let buttonProblem = null;
  if (!button.clipped) {
    const r = button.rect;
    if (!r) {
      buttonProblem = "no copy link button right of the panel's last row of buttons";
    } else if (Math.abs(r.height - rowHeight) > 2 || r.width > 8 * rowHeight) {
      buttonProblem = `right of the panel's last row of buttons is a ${r.width}×${r.height} ` +
                      `box at (${r.x}, ${r.y}), not one button`;
    }
  }
  const result = compareImages(actual, golden, {threshold: tolerance.threshold, region,
                                                excluded: button.rect ? [button.rect] : []});
  if (result.sizeMismatch) {
    return {pass: false, pixelsPass: false, summary: `size ${result.sizeMismatch}`, result};
  }
  const pixelsPass = result.overFraction <= tolerance.maxFraction &&
                     result.meanDelta <= tolerance.maxMean;
  const summary =
      `${result.over} px (${percent(result.overFraction)}, limit ` +
      `${percent(tolerance.maxFraction)}) differ by more than ${tolerance.threshold}, mean ` +
      `${result.meanDelta.toFixed(3)} (limit ${tolerance.maxMean}), max ${result.maxDelta}` +
      (button.rect ? `, copy link ${button.rect.width}×${button.rect.height} at ` +
                     `(${button.rect.x}, ${button.rect.y}) left out` : "") +
      (buttonProblem ? `; ${buttonProblem}` : "");
  return {pass: pixelsPass && !buttonProblem, pixelsPass, summary, result};
}
