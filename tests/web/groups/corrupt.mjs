// A bad link opens the default scene and says why in the page (#message): a #state= that
// is not base64url, one that decodes to a state of the wrong shape, an unknown preset.
import {jsonDifference} from "../json.mjs";
import {openPage, pageState, settle} from "../browser.mjs";

const BAD_FRAGMENTS = [
  "state=@@@notbase64",
  `state=${Buffer.from('{"scene": 42}').toString("base64url")}`,
  "preset=no-such-preset",
];

export default async function corrupt({browser, siteUrl, check, log}) {
  const plain = await openPage(browser, `${siteUrl}index.html`);
  await settle(plain);
  const defaultState = await pageState(plain);
  check(plain.problems.length === 0, `the page without a link: ${plain.problems.join("; ")}`);
  await plain.close();

  for (const fragment of BAD_FRAGMENTS) {
    const page = await openPage(browser, `${siteUrl}index.html#${fragment}`);
    // The message is put up before the first frame and stays 8 s: read it at once.
    const message = await page.$eval("#message", (box) => ({
      text: box.textContent, shown: getComputedStyle(box).display !== "none"}));
    await settle(page);
    log(`#${fragment}: "${message.text}"`);
    check(message.text !== "" && message.shown, `#${fragment} shows no message`);
    const difference = jsonDifference(defaultState, await pageState(page));
    check(difference === null, `#${fragment} does not open the default scene: ${difference}`);
    check(page.problems.length === 0, `#${fragment}: ${page.problems.join("; ")}`);
    await page.close();
  }
}
