// End-to-end test of `gr1x serve` in a headless Chromium: plays the steps of the paper's Fig. 4
// on Listing 2 by clicking the map, checks the blacked-out regions and the error of an illegal
// click, and saves a screenshot of each step.
//
// Then, on a spec without a map where the person plays the environment, checks the panel of
// variables and plays one step with the input controls.
//
// Usage: node play_test.mjs GR1X SPEC MAPLESS_SPEC SCREENSHOT_DIR
// Exit codes: 0 passed, 1 failed, 77 skipped (no Chromium or no playwright-core installed).

import { spawn } from "node:child_process";
import { existsSync, mkdirSync } from "node:fs";
import path from "node:path";

const [gr1x, spec, maplessSpec, shots] = process.argv.slice(2);
const chromiumPath = process.env.CHROMIUM || "/usr/bin/chromium";
if (!existsSync(chromiumPath)) {
  console.log(`SKIP: no Chromium at ${chromiumPath} (set CHROMIUM)`);
  process.exit(77);
}
let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch {
  console.log("SKIP: playwright-core is not installed (npm ci in tests/browser)");
  process.exit(77);
}
mkdirSync(shots, { recursive: true });

function fail(message) {
  throw new Error(message);
}
function expect(condition, message) {
  if (!condition) fail(message);
}

// Starts the server on a free port and resolves to its URL.
function startServer(file) {
  const child = spawn(gr1x, ["serve", file, "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
  return new Promise((resolve, reject) => {
    let out = "";
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) resolve({ child, url: m[0] });
    });
    child.on("exit", (code) => reject(new Error(`gr1x serve exited with ${code}`)));
  });
}

const { child, url } = await startServer(spec);
const mapless = await startServer(maplessSpec);
const browser = await chromium.launch({ executablePath: chromiumPath, headless: true, args: ["--no-sandbox"] });
let failed = false;
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector("#map [data-location]");
  await page.waitForFunction(() => document.getElementById("step").textContent === "0");

  const regionsOf = async (name) =>
    page.$$eval("#map [data-location]", (els, n) => els.filter((e) => e.dataset.regions.split(" ").includes(n)).map((e) => e.dataset.location), name);
  const blocked = async () =>
    (await page.$$eval("#map [data-location]", (els) => els.filter((e) => e.classList.contains("blocked")).map((e) => e.dataset.regions))).sort();
  const sensor = async (name) => page.$eval(`#sensors [data-variable="${name}"]`, (e) => e.classList.contains("on"));
  const step = async () => page.$eval("#step", (e) => e.textContent);
  const message = async () => page.$eval("#message", (e) => e.textContent);
  const click = async (region) => {
    const [piece] = await regionsOf(region);
    expect(piece, `no location of region ${region} on the map`);
    // Click the region's shape where it is (its own element, whatever lies on top of it).
    await page.$eval(`#map [data-location="${piece}"]`, (e) => e.dispatchEvent(new MouseEvent("click", { bubbles: true })));
  };
  const waitForStep = (n) => page.waitForFunction((k) => document.getElementById("step").textContent === String(k), n);
  const allBut = (open) => ["bedroom", "deck", "kitchen", "living", "dining", "porch"].filter((r) => !open.includes(r)).sort();

  // Fig. 4(a): in the deck, the environment turns person on; only deck and bedroom stay open.
  expect(await sensor("person"), "step 0: person should be on");
  expect(!(await sensor("fire")), "step 0: fire should be off");
  expect(JSON.stringify(await blocked()) === JSON.stringify(allBut(["deck", "bedroom"])), `step 0: blacked out ${await blocked()}`);
  expect((await page.textContent("#goal")).includes("Visit porch"), "the goal is shown");
  await page.screenshot({ path: path.join(shots, "fig4a_step0.png") });

  // An illegal click: the kitchen, while the person is there.
  await click("kitchen");
  await page.waitForFunction(() => document.getElementById("message").textContent.includes("violates"));
  expect((await message()).includes("If you are sensing person then do not kitchen"), `illegal click: ${await message()}`);
  expect(await page.isDisabled("#execute"), "an illegal choice cannot be executed");
  await page.screenshot({ path: path.join(shots, "illegal_kitchen.png") });

  // Fig. 4(b): to the bedroom; fire on, person off.
  await click("bedroom");
  await page.waitForFunction(() => document.getElementById("message").textContent === "");
  expect((await page.textContent("#choice")).includes("Move to region bedroom"), "the destination is shown");
  await page.click("#execute");
  await waitForStep(1);
  expect(await sensor("fire"), "step 1: fire should be on");
  expect(!(await sensor("person")), "step 1: person should be off");
  expect(JSON.stringify(await blocked()) === JSON.stringify(allBut(["deck", "bedroom"])), `step 1: blacked out ${await blocked()}`);
  await page.screenshot({ path: path.join(shots, "fig4b_step1.png") });

  // Fig. 4(c): back to the deck; person on again.
  await click("deck");
  await page.click("#execute");
  await waitForStep(2);
  expect(await sensor("person"), "step 2: person should be on again");
  expect(!(await sensor("fire")), "step 2: fire should be off again");
  expect((await page.$$("#history tr")).length === 4, "the history has a header and three steps");
  await page.screenshot({ path: path.join(shots, "fig4c_step2.png") });

  // The radio is forbidden outright: toggling it blacks out every region and names the sentence.
  await page.click('#controls [data-variable="radio"]');
  await page.waitForFunction(() => document.getElementById("message").textContent.includes("radio"));
  expect((await blocked()).length === 6, "with the radio on no region is open");
  await page.click('#controls [data-variable="radio"]');
  await page.waitForFunction(() => document.getElementById("message").textContent === "");

  await page.click("#undo");
  await waitForStep(1);
  await page.click("#restart");
  await waitForStep(0);
  expect(errors.length === 0, `errors in the page: ${errors.join("; ")}`);

  // Without a map: a panel of variables; the person plays the environment's input.
  const panel = await browser.newPage({ viewport: { width: 1200, height: 700 } });
  panel.on("pageerror", (e) => errors.push(e.message));
  await panel.goto(mapless.url);
  await panel.waitForFunction(() => document.getElementById("step").textContent === "0");
  expect(!(await panel.isVisible("#map")), "no map is drawn for a spec without one");
  expect((await panel.textContent("#variables")).includes("door_open = False"), "the panel lists the variables");
  expect((await panel.textContent("#role")).includes("environment"), "the person plays the environment");
  await panel.click('#controls [data-variable="door_open"]');
  await panel.waitForFunction(() => document.querySelector('#controls [data-variable="door_open"]').classList.contains("on"));
  await panel.click("#execute");
  await panel.waitForFunction(() => document.getElementById("step").textContent === "1");
  expect((await panel.textContent("#variables")).includes("door_open = True"), "the move was played");
  await panel.screenshot({ path: path.join(shots, "mapless_step1.png") });
  expect(errors.length === 0, `errors in the page: ${errors.join("; ")}`);
  console.log(`PASS: Fig. 4 played in the browser, and a step without a map; screenshots in ${shots}`);
} catch (e) {
  failed = true;
  console.error(`FAIL: ${e.message}`);
} finally {
  await browser.close();
  child.kill();
  mapless.child.kill();
}
process.exit(failed ? 1 : 0);
