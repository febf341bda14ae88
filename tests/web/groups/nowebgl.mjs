// A browser without WebGL2 (its 3D APIs turned off, as a locked-down or very old one has
// them): the page says so in words (#nowebgl) instead of a canvas, and never starts the
// app. Needs a browser of its own: WebGL is turned off at its launch (browser.mjs: Chromium's
// --disable-3d-apis, Firefox's webgl.disabled).
import {launchBrowser, loadPage} from "../browser.mjs";

export default async function nowebgl({browserName, siteUrl, check, log}) {
  const launched = await launchBrowser(browserName, {webgl: false});
  try {
    const page = await loadPage(launched.browser, `${siteUrl}index.html#preset=gunner-80`);
    await page.waitForNetworkIdle({idleTime: 500, timeout: 10000});  // all it will fetch
    const seen = await page.evaluate(() => ({
      text: document.getElementById("nowebgl")?.textContent ?? null,
      canvases: [...document.querySelectorAll("canvas")]
                    .filter((c) => c.getClientRects().length > 0).length,
      appScripts: [...document.scripts].filter((s) => s.src.endsWith("gimbal-lab.js")).length,
      appRan: typeof window.Module?._main === "function" || window.gimbalLab.frames > 0,
      // For the log: the page's <link rel=preload>s are fetched before it knows whether
      // there is WebGL2.
      fetched: performance.getEntriesByType("resource")
                   .map((e) => `${new URL(e.name).pathname.slice(1)} ` +
                               `${(e.encodedBodySize / 1024).toFixed(0)} KiB`),
    }));
    log(`#nowebgl: "${seen.text}"`);
    log(`fetched: ${seen.fetched.join(", ") || "nothing"}`);
    check(seen.text !== null, "no #nowebgl element in a browser without WebGL2");
    check(seen.text === null || seen.text.includes("WebGL2"),
          `#nowebgl does not mention WebGL2: "${seen.text}"`);
    check(seen.canvases === 0, `${seen.canvases} canvas(es) still in sight without WebGL2`);
    check(seen.appScripts === 0 && !seen.appRan,
          "the app's script was put into the page (or ran) without WebGL2");
    check(page.problems.length === 0, page.problems.join("; "));
    await page.close();
  } finally {
    await launched.close();
  }
}
