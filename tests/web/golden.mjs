// When the page's screenshot counts as the desktop's golden image (screenshots/NAME.png,
// `gimbal-lab snapshot` at 1280×720 on llvmpipe with 4× MSAA), and the one-line account
// of how far it is from it.
import {compareImages, findCopyLinkButton} from "./images.mjs";

// Measured on 2026-12-15 (Chromium 156, SwiftShader), over the 14 goldens, with the
// copy-link button left out, after the renderer began pushing translucent faces back by a
// polygon offset:
//  - some 67 000 to 211 000 pixels per image differ at all, 84 to 96 % of them by 1 or 2
//    levels: SwiftShader and llvmpipe round colours and blends differently. Hence a
//    threshold, not exact equality.
//  - Above that, the edges of triangles, lines and glyphs: the two rasterizers place their
//    MSAA samples differently, so an edge pixel's coverage (and colour) can differ by up to
//    157 levels. 77 to 421 pixels per image differ by more than 32 (at most 0.046 % of
//    the image, gunner-25). The limit, 0.1 %, is twice that.
//  - A few of those are the last digits of numbers computed differently in wasm and in the
//    x86-64 build, by up to 240 levels (rates-near-lock's Euler RK4 error 5.054° against
//    5.056°: RK4 passing 0.02° from the singularity amplifies rounding; rates-regular's
//    4.7e-13 against 4.8e-13).
//  - The mean of the per-pixel difference is 0.14 to 0.28 levels; the limit, 0.6, is twice
//    the worst.
// A wrong golden is far outside this: gunner-80's page against the gunner-25 golden differs
// in 95 800 pixels (10 %) by more than 32, mean 15; the closest pair of goldens measured
// (interpolate-regular's page against interpolate-near-lock) in 56 300 pixels (6 %), mean
// 7.8.
// Firefox needs no tolerance of its own: it renders through llvmpipe, as the goldens were.
// Measured on 2026-12-21 (Firefox 153 ESR, the same 14 goldens), its pages are nearly the
// goldens' bytes: the largest difference is 8 to 13 levels and the mean 0.001 to 0.019, but
// for one pixel of platform-pitch-over (46 levels) and the rates scenes' last digits above
// (90 and 118 pixels over 32, at most 0.013 %). None of its pages passes as another preset's
// golden either, of all 182 pairs: the closest is again interpolate-regular's page against
// interpolate-near-lock, 56 300 pixels (6 %), mean 7.6.
export const TOLERANCE = {threshold: 32, maxFraction: 0.001, maxMean: 0.6};

const percent = (fraction) => `${(fraction * 100).toFixed(3)} %`;

// Compares a page's screenshot with a golden, in `region` (default: all of it). `rowHeight`
// is the panel's widget row height (from the page's widget rects), to find the copy-link
// button by. Returns {pass, pixelsPass, summary, result}: `pixelsPass` is the
// tolerance alone, `pass` also needs the copy-link button where the golden's last row of
// buttons is in sight.
export function judge(actual, golden, rowHeight, region) {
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
  const result = compareImages(actual, golden, {threshold: TOLERANCE.threshold, region,
                                                excluded: button.rect ? [button.rect] : []});
  if (result.sizeMismatch) {
    return {pass: false, pixelsPass: false, summary: `size ${result.sizeMismatch}`, result};
  }
  const pixelsPass = result.overFraction <= TOLERANCE.maxFraction &&
                     result.meanDelta <= TOLERANCE.maxMean;
  const summary =
      `${result.over} px (${percent(result.overFraction)}, limit ` +
      `${percent(TOLERANCE.maxFraction)}) differ by more than ${TOLERANCE.threshold}, mean ` +
      `${result.meanDelta.toFixed(3)} (limit ${TOLERANCE.maxMean}), max ${result.maxDelta}` +
      (button.rect ? `, copy link ${button.rect.width}×${button.rect.height} at ` +
                     `(${button.rect.x}, ${button.rect.y}) left out` : "") +
      (buttonProblem ? `; ${buttonProblem}` : "");
  return {pass: pixelsPass && !buttonProblem, pixelsPass, summary, result};
}
