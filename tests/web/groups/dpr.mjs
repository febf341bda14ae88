// A screen of two device pixels per CSS pixel (a phone, a laptop's Retina screen): the
// canvas has the screen's pixels, not the page's (app/backends/web_context.cpp), and the
// panel's text is rasterised at that resolution, so its widgets are twice as many pixels
// tall. A resize of the page resizes the canvas, and the app draws on; idle before it, the
// page asked for no animation frames at all (BrowserHost::rest: an open page costs nothing).
import {openPage, pageWidgets, settle} from "../browser.mjs";

const PAGE = {width: 800, height: 600};
const RESIZED = {width: 1000, height: 700};

const IDLE_MS = 1000;

// Runs in the page before its scripts: counts the animation frames asked for.
function countAnimationFrames() {
  const request = window.requestAnimationFrame.bind(window);
  window.animationFramesAsked = 0;
  window.requestAnimationFrame = (callback) => {
    window.animationFramesAsked += 1;
    return request(callback);
  };
}

const canvasSize = (page) => page.$eval("#canvas", (c) => ({width: c.width, height: c.height}));
const frames = (page) => page.evaluate(() => window.gimbalLab.frames);

// A page at PAGE and `deviceScaleFactor`, drawn and idle: {page, height}, `height` the
// height of its elevation slider's rect (canvas pixels).
async function open(browser, siteUrl, deviceScaleFactor) {
  const page = await openPage(browser, `${siteUrl}index.html#preset=gunner-80`,
                              {viewport: {...PAGE, deviceScaleFactor},
                               onNewDocument: countAnimationFrames});
  await settle(page);
  const slider = (await pageWidgets(page)).elevation;
  if (!slider) throw new Error("the gunner panel published no 'elevation' widget");
  return {page, height: slider.height};
}

export default async function dpr({browser, siteUrl, check, log}) {
  const single = await open(browser, siteUrl, 1);
  check(single.page.problems.length === 0, `ratio 1: ${single.page.problems.join("; ")}`);
  await single.page.close();

  const {page, height} = await open(browser, siteUrl, 2);
  const canvas = await canvasSize(page);
  const ratio = height / single.height;
  log(`ratio 2 at ${PAGE.width}×${PAGE.height}: canvas ${canvas.width}×${canvas.height}, ` +
      `elevation slider ${height} px tall (${single.height} px at ratio 1: ×${ratio.toFixed(2)})`);
  check(canvas.width === 2 * PAGE.width && canvas.height === 2 * PAGE.height,
        `at ratio 2 the canvas is ${canvas.width}×${canvas.height}, not ` +
        `${2 * PAGE.width}×${2 * PAGE.height}`);
  check(Math.abs(ratio - 2) <= 0.3, `at ratio 2 the elevation slider is ${height} px tall, ` +
                                    `×${ratio.toFixed(2)} its ${single.height} px at ratio 1, ` +
                                    "not about twice (±15 %)");

  const asked = () => page.evaluate(() => window.animationFramesAsked);
  const askedBefore = await asked();
  await new Promise((resolve) => setTimeout(resolve, IDLE_MS));
  const askedIdle = (await asked()) - askedBefore;
  log(`idle for ${IDLE_MS} ms: ${askedIdle} animation frames asked for`);
  check(askedIdle === 0, `idle, the page asked for ${askedIdle} animation frames in ${IDLE_MS} ms`);

  const before = await frames(page);
  await page.setViewport({...RESIZED, deviceScaleFactor: 2});
  const wanted = {width: 2 * RESIZED.width, height: 2 * RESIZED.height};
  await page.waitForFunction(({width, height}) => {
    const c = document.getElementById("canvas");
    return c.width === width && c.height === height;
  }, {timeout: 10000}, wanted).catch(() => {});  // the checks below say what it became
  await settle(page);
  const resized = await canvasSize(page);
  const drawn = (await frames(page)) - before;
  log(`resized to ${RESIZED.width}×${RESIZED.height}: canvas ` +
      `${resized.width}×${resized.height}, ${drawn} frames drawn`);
  check(resized.width === wanted.width && resized.height === wanted.height,
        `after a resize to ${RESIZED.width}×${RESIZED.height} at ratio 2 the canvas is ` +
        `${resized.width}×${resized.height}, not ${wanted.width}×${wanted.height}`);
  check(drawn > 0, "the app drew no frame after the resize");
  check(page.problems.length === 0, `ratio 2: ${page.problems.join("; ")}`);
  await page.close();
}
