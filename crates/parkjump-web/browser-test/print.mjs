// The HTML reports printed to PDF by a real browser (Debian's chromium through
// playwright-core), at A4 and Letter: nothing wider than the printable page,
// figures scaled to its width and never taller than a page (so `break-inside:
// avoid` keeps each on one page), tables inside their column. Run by run.sh.
//
//   REPORTS    the report HTML files, separated by ':'
//   OUT        where the PDFs go (under target/); run.sh renders their pages to PNG
import { chromium } from "playwright-core";
import { mkdtempSync, rmSync, statSync } from "node:fs";
import { tmpdir } from "node:os";
import { basename, join } from "node:path";
import { pathToFileURL } from "node:url";
import assert from "node:assert/strict";

const REPORTS = (process.env.REPORTS || "").split(":").filter(Boolean);
const OUT = process.env.OUT;
assert.ok(REPORTS.length && OUT, "REPORTS and OUT must be set");

const MM_PX = 96 / 25.4;
// The report's CSS: `@page { margin: 15mm; }`.
const MARGIN_MM = 15;
const PAPERS = { A4: [210, 297], Letter: [215.9, 279.4] };
// Rounding of layout to device pixels.
const SLACK_PX = 1;

const profile = mkdtempSync(join(tmpdir(), "parkjump-chromium-print-"));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});

const failures = [];
try {
  for (const report of REPORTS) {
    for (const [paper, [wMm, hMm]] of Object.entries(PAPERS)) {
      const name = `${basename(report, ".html")}-${paper}`;
      const width = Math.floor((wMm - 2 * MARGIN_MM) * MM_PX);
      const height = Math.floor((hMm - 2 * MARGIN_MM) * MM_PX);
      const page = await context.newPage();
      const errors = [];
      page.on("pageerror", (e) => errors.push(e.message));
      page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) errors.push(`fetched ${r.url()}`); });
      // Lay the page out as the printer does: print media, the printable width.
      await page.setViewportSize({ width, height });
      await page.emulateMedia({ media: "print" });
      await page.goto(pathToFileURL(report).href);
      const found = await page.evaluate(([width, height, slack]) => {
        const bad = [];
        const what = (e) => `<${e.tagName.toLowerCase()}${e.id ? "#" + e.id : ""}${e.className && typeof e.className === "string" ? "." + e.className : ""}> "${(e.textContent || "").trim().slice(0, 40)}"`;
        const doc = document.documentElement;
        if (doc.scrollWidth > width + slack) bad.push(`the page is ${doc.scrollWidth} px wide, the printable width ${width} px`);
        for (const e of document.body.querySelectorAll("*")) {
          const r = e.getBoundingClientRect();
          if (r.width === 0 && r.height === 0) continue;
          if (e.closest("svg") && e.tagName.toLowerCase() !== "svg") continue; // inside a figure: the figure is checked
          if (r.left < -slack || r.right > width + slack) bad.push(`${what(e)} spans ${r.left.toFixed(0)}..${r.right.toFixed(0)} px, past the printable width ${width} px`);
        }
        for (const t of document.querySelectorAll("table")) {
          if (t.scrollWidth > t.parentElement.clientWidth + slack) bad.push(`${what(t)}: table ${t.scrollWidth} px in a ${t.parentElement.clientWidth} px column`);
        }
        for (const c of document.querySelectorAll("td, th")) {
          if (c.scrollWidth > c.clientWidth + slack) bad.push(`${what(c)}: cell content ${c.scrollWidth} px in a ${c.clientWidth} px cell`);
        }
        const svgs = [...document.querySelectorAll("svg")];
        if (!svgs.length) bad.push("no figure");
        for (const s of svgs) {
          const r = s.getBoundingClientRect();
          const column = s.parentElement.getBoundingClientRect().width;
          if (Math.abs(r.width - column) > slack) bad.push(`a figure is ${r.width.toFixed(0)} px wide in a ${column.toFixed(0)} px column: figures scale to the width`);
          if (r.height > height) bad.push(`a figure is ${r.height.toFixed(0)} px tall, more than a page (${height} px): it would be split`);
          const holder = s.closest("figure") || s.parentElement;
          const avoid = getComputedStyle(holder).breakInside;
          if (avoid !== "avoid" && avoid !== "avoid-page") bad.push(`a figure's ${holder.tagName.toLowerCase()} has break-inside: ${avoid}, not avoid`);
        }
        for (const tr of document.querySelectorAll("tr")) {
          const b = getComputedStyle(tr).breakInside;
          if (b !== "avoid" && b !== "avoid-page") { bad.push(`table rows have break-inside: ${b}`); break; }
        }
        return { bad, figures: svgs.length, tables: document.querySelectorAll("table").length };
      }, [width, height, SLACK_PX]);
      const pdf = join(OUT, `${name}.pdf`);
      await page.pdf({ path: pdf, format: paper, printBackground: true });
      assert.ok(statSync(pdf).size > 10000, `${pdf} was written`);
      for (const b of [...found.bad, ...errors]) failures.push(`${name}: ${b}`);
      console.log(`${name}: ${found.figures} figures, ${found.tables} tables at ${width} × ${height} px printable; ${found.bad.length} problems`);
      await page.close();
    }
  }
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
assert.deepEqual(failures, [], "the reports print without anything cut off");
console.log(`print test passed; PDFs in ${OUT}`);
