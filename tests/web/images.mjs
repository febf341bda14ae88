// RGBA images ({width, height, data}) from and to PNG, and their comparison in the style of
// Filament's renderdiff and Magnum's CompareImage: per pixel the largest channel
// difference, then how many pixels exceed a threshold and the mean over the image.
import fs from "node:fs";
import {PNG} from "pngjs";

export function decodePng(buffer) {
  const png = PNG.sync.read(buffer);
  return {width: png.width, height: png.height, data: png.data};
}

export const readPng = (file) => decodePng(fs.readFileSync(file));

export function writePng(file, image) {
  const png = new PNG({width: image.width, height: image.height});
  image.data.copy(png.data);
  fs.writeFileSync(file, PNG.sync.write(png));
}

// {x, y, width, height} rectangles, right and bottom exclusive.
const inside = (r, x, y) => x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;

// Compares `actual` with `expected` over `region` (default: all) minus the `excluded`
// rectangles. Per pixel d = max over R, G, B, A of |actual − expected| (0..255). Returns
// {sizeMismatch, pixels, maxDelta, meanDelta, over, overFraction, diff}, where `over`
// counts the pixels with d > threshold and `diff` is an image of the comparison: the
// expected image dimmed, red where d > threshold, turning yellow as d nears the threshold,
// blue on excluded pixels, darker outside the region.
export function compareImages(actual, expected, {threshold, region, excluded = []}) {
  if (actual.width !== expected.width || actual.height !== expected.height) {
    return {sizeMismatch: `${actual.width}×${actual.height} against ` +
                          `${expected.width}×${expected.height}`};
  }
  const {width, height} = expected;
  const area = region ?? {x: 0, y: 0, width, height};
  const diff = {width, height, data: Buffer.alloc(width * height * 4)};
  let pixels = 0, over = 0, maxDelta = 0, sum = 0;
  for (let y = 0; y < height; ++y) {
    for (let x = 0; x < width; ++x) {
      const i = (y * width + x) * 4;
      const grey = (expected.data[i] + expected.data[i + 1] + expected.data[i + 2]) / 12;
      let colour = [grey, grey, grey];
      if (!inside(area, x, y)) {
        colour = [grey / 2, grey / 2, grey / 2];
      } else if (excluded.some((r) => inside(r, x, y))) {
        colour = [0, 0, 160];
      } else {
        let d = 0;
        for (let c = 0; c < 4; ++c) {
          d = Math.max(d, Math.abs(actual.data[i + c] - expected.data[i + c]));
        }
        pixels += 1;
        sum += d;
        maxDelta = Math.max(maxDelta, d);
        if (d > threshold) {
          over += 1;
          colour = [255, 0, 0];
        } else if (d > 0) {  // from grey towards yellow as d nears the threshold
          const k = d / threshold;
          colour = [grey + (255 - grey) * k, grey + (255 - grey) * k, grey * (1 - k)];
        }
      }
      diff.data[i] = colour[0];
      diff.data[i + 1] = colour[1];
      diff.data[i + 2] = colour[2];
      diff.data[i + 3] = 255;
    }
  }
  return {pixels, maxDelta, meanDelta: pixels ? sum / pixels : 0, over,
          overFraction: pixels ? over / pixels : 0, diff};
}

const samePixel = (image, x, y, rgba) => {
  const i = (y * image.width + x) * 4;
  return image.data[i] === rgba[0] && image.data[i + 1] === rgba[1] &&
         image.data[i + 2] === rgba[2] && image.data[i + 3] === rgba[3];
};
const pixelAt = (image, x, y) => {
  const i = (y * image.width + x) * 4;
  return [...image.data.subarray(i, i + 4)];
};

// Where the panel ends: it spans from the left edge (past its 1-pixel border) to the first
// pixel along the window's second row that is not the panel's flat background (its right
// border or scroll bar). Returns that pixel's x.
export function panelRight(image) {
  const background = pixelAt(image, 2, 2);
  let right = 2;
  while (right < image.width && samePixel(image, right, 2, background)) ++right;
  return right;
}

// The web page's one addition to the desktop layout: the "copy link" button, right of
// "screenshot" in the panel's last row of buttons. It has no widget rect (it is an ImGui
// button like the others), so this finds it from the images themselves:
//  - the panel ends at panelRight(golden);
//  - the lowest band of rows with anything but the background in it, in the golden, is the
//    panel's last visible thing. It is the last row of buttons when it is one widget row
//    tall (`rowHeight`: ImGui's frame height, the height of the page's widget rects) with
//    at least that much background below it. Anything else (a separator, the top of a row
//    cut off, content down to the bottom) means the panel's contents are taller than the
//    window and the button row is out of sight: {clipped: true};
//  - in the button row the page has one more box, right of where the golden's row ends
//    (the desktop's row ends at "screenshot"): its bounding box is the button, {rect}.
//    Nothing there: {rect: null}, for the caller to report.
export function findCopyLinkButton(page, golden, rowHeight) {
  const {height} = golden;
  const background = pixelAt(golden, 2, 2);
  const right = panelRight(golden);
  const content = (image, y) => {
    let last = -1;
    for (let x = 2; x < right; ++x) if (!samePixel(image, x, y, background)) last = x;
    return last;  // the rightmost pixel that is not background, or -1
  };
  let y1 = height - 2;  // above the panel's 1-pixel border
  while (y1 > 0 && content(golden, y1) < 0) --y1;
  let y0 = y1;
  while (y0 > 0 && content(golden, y0 - 1) >= 0) --y0;
  if (y1 - y0 + 1 < rowHeight - 2 || height - 2 - y1 < rowHeight) return {clipped: true};
  let rowEnd = 2;
  for (let y = y0; y <= y1; ++y) rowEnd = Math.max(rowEnd, content(golden, y));
  let box = null;
  for (let y = y0; y <= y1; ++y) {
    for (let x = rowEnd + 1; x < right; ++x) {
      if (samePixel(page, x, y, background)) continue;
      box ??= {x0: x, y0: y, x1: x, y1: y};
      box.x0 = Math.min(box.x0, x);
      box.x1 = Math.max(box.x1, x);
      box.y0 = Math.min(box.y0, y);
      box.y1 = Math.max(box.y1, y);
    }
  }
  return {rect: box && {x: box.x0, y: box.y0, width: box.x1 - box.x0 + 1,
                        height: box.y1 - box.y0 + 1}};
}
