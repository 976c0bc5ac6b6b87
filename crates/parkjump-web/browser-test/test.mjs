// The parkjump pages in a real browser (Debian's chromium through playwright-core).
// Run by run.sh, which starts `parkjump serve --port 0` and passes its address.
//
//   BASE_URL   the server, e.g. http://127.0.0.1:41234
//   PARKJUMP   the binary (to read the downloaded TOML spec back)
//   OUT        where screenshots and downloads go (under target/)
//   SURVEY     a survey CSV to upload on /analyze
import { chromium } from "playwright-core";
import { execFileSync } from "node:child_process";
import { mkdtempSync, mkdirSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import assert from "node:assert/strict";

const BASE = process.env.BASE_URL;
const PARKJUMP = process.env.PARKJUMP;
const OUT = process.env.OUT;
const SURVEY = process.env.SURVEY;
assert.ok(BASE && PARKJUMP && OUT && SURVEY, "BASE_URL, PARKJUMP, OUT and SURVEY must be set");
mkdirSync(OUT, { recursive: true });

const profile = mkdtempSync(join(tmpdir(), "parkjump-chromium-"));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  acceptDownloads: true,
  viewport: { width: 1400, height: 900 },
  args: [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
  ],
});

const problems = [];
function watch(page, name) {
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`${name}: console error: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`${name}: page error: ${e.message}`));
  page.on("request", (r) => {
    const u = r.url();
    if (!u.startsWith(BASE) && !u.startsWith("blob:") && !u.startsWith("data:")) problems.push(`${name}: fetched outside the server: ${u}`);
  });
  return page;
}

async function post(path, body) {
  const r = await fetch(BASE + path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const text = await r.text();
  assert.equal(r.status, 200, `${path} ${JSON.stringify(body).slice(0, 200)}: ${text}`);
  return JSON.parse(text);
}

/** Every `[data-key]` on the page: {key: text}. */
async function numbers(page) {
  return page.$$eval(".numbers [data-key]", (els) => Object.fromEntries(els.map((e) => [e.dataset.key, e.textContent])));
}

async function waitForResult(page) {
  await page.waitForFunction(() => {
    const el = document.querySelector('[data-key="design_speed_m_s"], [data-key="max_efh_m"]');
    return el && el.textContent && el.textContent !== "–" && document.querySelector("#figure svg") && /up to date/.test(document.querySelector("#status").textContent);
  });
}

/** The API inputs a page URL holds (the page state is its query). */
function inputsOf(url) {
  const out = {};
  for (const [k, v] of new URL(url).searchParams) out[k] = v !== "" && Number.isFinite(Number(v)) ? Number(v) : v === "true" ? true : v;
  return out;
}

function shown(v, decimals) {
  const s = v.toFixed(decimals);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
}

try {
  // ---- the design page: drag the slope slider, numbers and figure follow
  const page = watch(await context.newPage(), "design");
  await page.goto(BASE + "/");
  await waitForResult(page);
  await page.screenshot({ path: join(OUT, "design.png"), fullPage: true });
  const before = await numbers(page);
  const figureBefore = await page.$eval("#figure svg", (s) => s.outerHTML);
  assert.ok(Number(before.design_speed_m_s) > 5, `design speed shown: ${before.design_speed_m_s}`);

  const slider = page.locator('input[type="range"][name="slope_deg"]');
  await slider.focus();
  for (let i = 0; i < 10; i++) await page.keyboard.press("ArrowRight"); // 10 steps of 0.5°: 15° → 20°
  await page.waitForFunction((v) => document.querySelector('[data-key="design_speed_m_s"]').textContent !== v, before.design_speed_m_s);
  await waitForResult(page);
  assert.equal(await page.inputValue('input[type="number"][name="slope_deg"]'), "20", "the number box follows the slider");
  const after = await numbers(page);
  const figureAfter = await page.$eval("#figure svg", (s) => s.outerHTML);
  assert.notEqual(after.design_speed_m_s, before.design_speed_m_s, "design speed changes with the slope");
  assert.notEqual(after.lip_height_m, before.lip_height_m, "lip height changes with the slope");
  assert.notEqual(figureAfter, figureBefore, "the figure changes with the slope");
  const url = page.url();
  assert.match(url, /slope_deg=20/, `the URL holds the state: ${url}`);

  // The numbers shown are the API's (= the CLI's --json) for the inputs in the URL.
  const api = await post("/api/design", inputsOf(url));
  for (const [key, decimals] of [["design_speed_m_s", 2], ["jump_length_m", 2], ["lip_height_m", 2], ["max_efh_m", 2], ["snow_area_m2", 1]]) {
    assert.equal(after[key], shown(api[key], decimals), `${key} on the page`);
  }
  const warnings = await page.$$eval("#warnings li", (li) => li.map((l) => l.textContent));
  assert.deepEqual(warnings, api.warnings, "every warning is listed");
  const sheetRows = await page.$$eval("#build-sheet tbody tr", (r) => r.length);
  assert.equal(sheetRows, api.build_sheet.length, "the build sheet table has every station");
  // Every number shown is in an element whose data-key is its JSON key (cells too).
  const bare = await page.$$eval("#build-sheet td:not(.text):not([data-key])", (c) => c.length);
  assert.equal(bare, 0, "every build sheet number has its data-key");
  const depth = await page.$eval('#build-sheet tbody tr:last-child td[data-key="snow_depth_m"]', (c) => c.textContent);
  assert.equal(depth, shown(api.build_sheet[api.build_sheet.length - 1].snow_depth_m, 2), "the last station's snow depth");

  // A shared link reproduces the design.
  const shared = watch(await context.newPage(), "shared link");
  await shared.goto(url);
  await waitForResult(shared);
  assert.deepEqual(await numbers(shared), after, "a shared URL gives the same numbers");
  await shared.close();

  // Downloads: the build sheet, and the TOML spec read back by `parkjump design --spec`.
  const [sheet] = await Promise.all([page.waitForEvent("download"), page.click("#dl-sheet")]);
  const sheetPath = join(OUT, "build-sheet.csv");
  await sheet.saveAs(sheetPath);
  const csvLines = readFileSync(sheetPath, "utf8").trim().split("\n").filter((l) => !l.startsWith("#"));
  assert.match(csvLines[0], /snow_depth_m/, `build sheet header: ${csvLines[0]}`);
  assert.ok(csvLines.length >= api.build_sheet.length, `build sheet rows: ${csvLines.length}`);
  const [spec] = await Promise.all([page.waitForEvent("download"), page.click("#dl-toml")]);
  const specPath = join(OUT, "jump.toml");
  await spec.saveAs(specPath);
  const fromSpec = JSON.parse(execFileSync(PARKJUMP, ["design", "--spec", specPath, "--json"], { encoding: "utf8" }));
  for (const key of ["design_speed_m_s", "jump_length_m", "lip_height_m", "snow_area_m2", "max_efh_m"]) {
    assert.equal(fromSpec[key], api[key], `${key} from the downloaded TOML spec`);
  }
  for (const id of ["#dl-svg", "#dl-json"]) {
    const [d] = await Promise.all([page.waitForEvent("download"), page.click(id)]);
    await d.saveAs(join(OUT, d.suggestedFilename()));
  }
  // The advanced group opens and its inputs recompute too.
  await page.click("#advanced summary");
  await page.fill('input[name="design_pop_m_s"]', "1.2");
  await page.waitForFunction(() => /design_pop_m_s=1.2/.test(location.search));
  await waitForResult(page);
  await page.screenshot({ path: join(OUT, "design-advanced.png"), fullPage: true });

  // ---- the analysis page: upload a survey, see its stations
  const an = watch(await context.newPage(), "analyze");
  await an.goto(BASE + "/analyze");
  await an.fill('input[type="number"][name="takeoff_deg"]', "20");
  await an.setInputFiles('input[name="survey"]', SURVEY);
  await an.waitForSelector("#stations table tbody tr");
  await waitForResult(an);
  const stations = await an.$$eval("#stations table tbody tr", (r) => r.length);
  const analysis = await post("/api/analyze", { survey_csv: readFileSync(SURVEY, "utf8"), takeoff_deg: 20 });
  assert.equal(stations, analysis.stations.length, "one table row per station");
  assert.equal((await numbers(an)).max_efh_m, shown(analysis.max_efh_m, 2), "max EFH of the analysis");
  await an.screenshot({ path: join(OUT, "analyze.png"), fullPage: true });
  const [st] = await Promise.all([an.waitForEvent("download"), an.click("#dl-csv")]);
  await st.saveAs(join(OUT, "stations.csv"));

  // ---- tabletop and sweep
  const tt = watch(await context.newPage(), "tabletop");
  await tt.goto(BASE + "/tabletop");
  await waitForResult(tt);
  await tt.waitForSelector("#study-figure svg");
  await tt.screenshot({ path: join(OUT, "tabletop.png"), fullPage: true });
  const sw = watch(await context.newPage(), "sweep");
  await sw.goto(BASE + "/sweep");
  await waitForResult(sw);
  await sw.screenshot({ path: join(OUT, "sweep.png"), fullPage: true });

  // ---- a bad value is shown as the API's error, and the page recovers
  await page.fill('input[type="number"][name="efh_m"]', "9");
  await page.waitForSelector("#error.shown");
  const err = await page.textContent("#error");
  assert.match(err, /efh_m/, `the error names the key: ${err}`);
  await page.fill('input[type="number"][name="efh_m"]', "1");
  await page.waitForSelector("#error:not(.shown)", { state: "attached" });
  // The 422 above is the one console message allowed (the browser logs failed requests).
  const unexpected = problems.filter((p) => !/status of 422/.test(p));
  assert.deepEqual(unexpected, [], "no console errors, no fetch outside the server");
  console.log(`browser test passed; screenshots in ${OUT}`);
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
