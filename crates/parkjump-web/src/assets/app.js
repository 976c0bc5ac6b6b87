// parkjump workbench: the pages' behaviour. No framework, no network beyond
// this server: every number comes from the JSON API, which answers what the
// command line's --json prints; the main figures are the SVG its --svg writes.
"use strict";

const $ = (s, el = document) => el.querySelector(s);
const $$ = (s, el = document) => [...el.querySelectorAll(s)];

class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

/** POSTs `inputs` to `path`; resolves to the response text, rejects with the API's error message. */
async function post(path, inputs, signal) {
  const r = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(inputs),
    signal,
  });
  const text = await r.text();
  if (!r.ok) {
    let message = text;
    try {
      message = JSON.parse(text).error || text;
    } catch (_) {
      /* not JSON: keep the text */
    }
    throw new ApiError(r.status, message || r.statusText);
  }
  return text;
}

function setStatus(text, kind) {
  const s = $("#status");
  if (!s) return;
  s.textContent = text;
  s.className = "status" + (kind ? " " + kind : "");
}

function showError(message) {
  const box = $("#error");
  if (!box) return;
  box.textContent = message || "";
  box.classList.toggle("shown", !!message);
}

function download(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** A number as the page shows it: fixed decimals, no "-0". */
function fmt(v, decimals) {
  if (v === null || v === undefined) return "–";
  if (typeof v !== "number") return String(v);
  const s = v.toFixed(decimals);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
}

function lookup(obj, path) {
  return path.split(".").reduce((o, k) => (o === null || o === undefined ? undefined : o[k]), obj);
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

// ---------------------------------------------------------------- forms

/** The API inputs of a form: every named, enabled, non-empty field (a slider and its number box share a name). */
function collect(form) {
  const out = {};
  for (const el of form.elements) {
    if (!el.name || el.disabled || "local" in el.dataset) continue;
    if (el.type === "range" || el.type === "file" || el.type === "radio" || el.type === "button") continue;
    if (el.type === "checkbox") {
      if (el.checked) out[el.name] = true;
      continue;
    }
    const v = el.value.trim();
    if (v === "") continue;
    if (el.type === "number") {
      const n = Number(v);
      out[el.name] = Number.isFinite(n) ? n : v;
    } else {
      out[el.name] = v;
    }
  }
  return out;
}

/** Keeps each slider and its number box together; calls `changed` on every edit. */
function bindForm(form, changed) {
  for (const range of $$('input[type="range"]', form)) {
    const box = form.querySelector(`input[type="number"][name="${range.name}"]`);
    if (!box) continue;
    range.addEventListener("input", () => {
      box.value = range.value;
      changed();
    });
    box.addEventListener("input", () => {
      if (box.value !== "") range.value = box.value;
    });
  }
  form.addEventListener("input", (e) => {
    if (e.target.type !== "range" && e.target.type !== "file") changed();
  });
  form.addEventListener("change", (e) => {
    if (e.target.type === "checkbox" || e.target.tagName === "SELECT") changed();
  });
  form.addEventListener("submit", (e) => e.preventDefault());
}

/** Sets a field (and its slider) from text. */
function setField(form, name, value) {
  for (const el of $$(`[name="${name}"]`, form)) {
    if (el.type === "checkbox") el.checked = value === "true" || value === true;
    else if (el.type === "radio") el.checked = el.value === value;
    else if (el.type !== "file") el.value = value;
  }
}

/** The page state lives in the URL query: a shared link reproduces the page. */
function saveToURL(inputs, extra = {}) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries({ ...inputs, ...extra })) {
    if (typeof v === "string" && v.length > 200) continue; // uploads stay out of links
    q.set(k, String(v));
  }
  const url = location.pathname + (q.toString() ? "?" + q.toString() : "");
  history.replaceState(null, "", url);
}

function loadFromURL(form) {
  const q = new URLSearchParams(location.search);
  for (const [k, v] of q) setField(form, k, v);
  return q;
}

/**
 * A live computation: `run(signal)` is called after `delay` ms of quiet; a
 * newer call aborts the older one, and an answer that arrives after a newer
 * request was made is discarded.
 */
function liveRunner(run, delay = 90) {
  let timer = 0;
  let seq = 0;
  let controller = null;
  return function schedule(now) {
    clearTimeout(timer);
    const go = async () => {
      const id = ++seq;
      if (controller) controller.abort();
      controller = new AbortController();
      const signal = controller.signal;
      setStatus("computing…", "busy");
      $$("#figure").forEach((f) => f.classList.add("stale"));
      try {
        const apply = await run(signal);
        if (id !== seq) return; // a newer request is on its way
        apply();
        showError("");
        setStatus("up to date");
      } catch (e) {
        if (e.name === "AbortError" || id !== seq) return;
        showError(e.message);
        setStatus(e.status ? `error ${e.status}` : "error", "error");
      } finally {
        if (id === seq) $$("#figure").forEach((f) => f.classList.remove("stale"));
      }
    };
    if (now) go();
    else timer = setTimeout(go, delay);
  };
}

// ---------------------------------------------------------------- results

/** Fills every `[data-key]` element from the result (`data-path` for nested keys). */
function renderNumbers(result) {
  for (const el of $$(".numbers [data-key]")) {
    const v = lookup(result, el.dataset.path || el.dataset.key);
    const decimals = el.dataset.decimals !== undefined ? Number(el.dataset.decimals) : 2;
    el.textContent = fmt(v, decimals);
    const card = el.closest(".num");
    if (card && card.dataset.limit) card.classList.toggle("over", typeof v === "number" && v > Number(card.dataset.limit));
  }
}

function renderWarnings(list) {
  const ul = $("#warnings");
  ul.innerHTML = "";
  for (const w of list || []) {
    const li = document.createElement("li");
    li.textContent = w;
    ul.appendChild(li);
  }
  const none = $("#no-warnings");
  if (none) none.hidden = (list || []).length > 0;
}

function renderFigure(el, svg) {
  el.innerHTML = svg.replace(/^<\?xml[^>]*>\s*/, "");
}

/** A column heading from a JSON key: `snow_depth_m` → "snow depth (m)". */
function heading(key) {
  const units = { m: "m", ft: "ft", m_s: "m/s", deg: "°", s: "s", m2: "m²", g: "g", kg: "kg" };
  for (const [suffix, unit] of Object.entries(units).sort((a, b) => b[0].length - a[0].length)) {
    if (key.endsWith("_" + suffix)) return `${key.slice(0, -suffix.length - 1).replace(/_/g, " ")} (${unit})`;
  }
  return key.replace(/_/g, " ");
}

/** An HTML table of `rows` (objects) with the given columns; `rowClass(row)` adds a class. */
function tableHtml(rows, columns, decimals = 2, rowClass = () => "") {
  const head = columns.map((c) => `<th class="${typeof rows[0]?.[c] === "number" ? "" : "text"}">${escapeHtml(heading(c))}</th>`);
  const body = rows.map((r) => {
    const cells = columns.map((c) => {
      const v = r[c];
      // Every number shown sits in an element whose data-key is its JSON key.
      return typeof v === "number" ? `<td data-key="${escapeHtml(c)}">${fmt(v, decimals)}</td>` : `<td class="text">${escapeHtml(v ?? "")}</td>`;
    });
    return `<tr class="${rowClass(r)}">${cells.join("")}</tr>`;
  });
  return `<table><thead><tr>${head.join("")}</tr></thead><tbody>${body.join("")}</tbody></table>`;
}

function csvText(rows, columns, decimals = 3) {
  const cell = (v) => (typeof v === "number" ? fmt(v, decimals) : /[",\n]/.test(String(v ?? "")) ? `"${String(v).replace(/"/g, '""')}"` : String(v ?? ""));
  return [columns.join(","), ...rows.map((r) => columns.map((c) => cell(r[c])).join(","))].join("\n") + "\n";
}

function ordered(rows, preferred) {
  const keys = rows.length ? Object.keys(rows[0]) : [];
  return [...preferred.filter((k) => keys.includes(k)), ...keys.filter((k) => !preferred.includes(k))];
}

function readFile(file, binary) {
  return new Promise((resolve, reject) => {
    const r = new FileReader();
    r.onload = () => resolve(r.result);
    r.onerror = () => reject(r.error);
    if (binary) r.readAsDataURL(file);
    else r.readAsText(file);
  });
}

/** A file input that also takes drops on its box; `loaded({name, text?, base64?})`. */
function bindFile(input, drop, loaded) {
  const take = async (file) => {
    if (!file) return;
    const xlsx = /\.xlsx$/i.test(file.name);
    const data = await readFile(file, xlsx);
    loaded(xlsx ? { name: file.name, base64: String(data).split(",")[1] } : { name: file.name, text: data });
  };
  input.addEventListener("change", () => take(input.files[0]));
  if (drop) {
    drop.addEventListener("dragover", (e) => {
      e.preventDefault();
      drop.classList.add("over");
    });
    drop.addEventListener("dragleave", () => drop.classList.remove("over"));
    drop.addEventListener("drop", (e) => {
      e.preventDefault();
      drop.classList.remove("over");
      take(e.dataTransfer.files[0]);
    });
  }
}

// ---------------------------------------------------------------- small SVG charts

const PALETTE = ["#1565c0", "#e65100", "#2e7d32", "#6a1b9a", "#c62828", "#00838f", "#5d4037", "#ad1457"];

function niceTicks(lo, hi, n = 6) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / n;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 2.5, 5, 10].map((k) => k * mag).find((s) => s >= raw) || raw;
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return out;
}

function tickLabel(t) {
  return Math.abs(t) >= 100 || Number.isInteger(t) ? String(Math.round(t)) : String(Number(t.toPrecision(3)));
}

/** Axes and a plot area: returns {svg parts, x(), y()} for a chart of the given ranges. */
function frame(opts) {
  const W = opts.width || 800;
  const H = opts.height || 380;
  const m = { l: 62, r: 18, t: 16, b: 46 };
  const [x0, x1] = opts.x;
  const [y0, y1] = opts.y;
  const x = (v) => m.l + ((v - x0) / (x1 - x0 || 1)) * (W - m.l - m.r);
  const y = (v) => H - m.b - ((v - y0) / (y1 - y0 || 1)) * (H - m.t - m.b);
  const parts = [];
  parts.push(`<rect x="0" y="0" width="${W}" height="${H}" fill="#fff"/>`);
  const grid = opts.grid !== false;
  for (const t of niceTicks(x0, x1)) {
    if (grid) parts.push(`<line x1="${x(t)}" x2="${x(t)}" y1="${m.t}" y2="${H - m.b}" stroke="#e6ebf0"/>`);
    else parts.push(`<line x1="${x(t)}" x2="${x(t)}" y1="${H - m.b}" y2="${H - m.b + 5}" stroke="#888"/>`);
    parts.push(`<text x="${x(t)}" y="${H - m.b + 16}" font-size="12" text-anchor="middle" fill="#444">${tickLabel(t)}</text>`);
  }
  for (const t of niceTicks(y0, y1, 5)) {
    if (grid) parts.push(`<line x1="${m.l}" x2="${W - m.r}" y1="${y(t)}" y2="${y(t)}" stroke="#e6ebf0"/>`);
    else parts.push(`<line x1="${m.l - 5}" x2="${m.l}" y1="${y(t)}" y2="${y(t)}" stroke="#888"/>`);
    parts.push(`<text x="${m.l - 7}" y="${y(t) + 4}" font-size="12" text-anchor="end" fill="#444">${tickLabel(t)}</text>`);
  }
  parts.push(`<rect x="${m.l}" y="${m.t}" width="${W - m.l - m.r}" height="${H - m.t - m.b}" fill="none" stroke="#888"/>`);
  parts.push(`<text x="${(m.l + W - m.r) / 2}" y="${H - 8}" font-size="13" text-anchor="middle">${escapeHtml(opts.xlabel)}</text>`);
  parts.push(
    `<text x="16" y="${(m.t + H - m.b) / 2}" font-size="13" text-anchor="middle" transform="rotate(-90 16 ${(m.t + H - m.b) / 2})">${escapeHtml(opts.ylabel)}</text>`,
  );
  const open = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif">`;
  return { W, H, m, x, y, parts, open };
}

/** A line chart: series [{name, points:[[x,y]], color, dash}], hlines/vlines [{at, label, color}]. */
function lineChart(opts) {
  const pts = opts.series.flatMap((s) => s.points).filter((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]));
  const ys = pts.map((p) => p[1]).concat((opts.hlines || []).map((h) => h.at));
  const xs = pts.map((p) => p[0]).concat((opts.vlines || []).map((v) => v.at).filter(Number.isFinite));
  const f = frame({ ...opts, x: [Math.min(...xs), Math.max(...xs)], y: [Math.min(0, ...ys), Math.max(...ys) * 1.08] });
  for (const h of opts.hlines || []) {
    f.parts.push(`<line x1="${f.m.l}" x2="${f.W - f.m.r}" y1="${f.y(h.at)}" y2="${f.y(h.at)}" stroke="${h.color || "#000"}" stroke-dasharray="6 4"/>`);
    f.parts.push(`<text x="${f.W - f.m.r - 4}" y="${f.y(h.at) - 5}" font-size="12" text-anchor="end">${escapeHtml(h.label)}</text>`);
  }
  for (const v of opts.vlines || []) {
    if (!Number.isFinite(v.at)) continue;
    f.parts.push(`<line x1="${f.x(v.at)}" x2="${f.x(v.at)}" y1="${f.m.t}" y2="${f.H - f.m.b}" stroke="${v.color}" stroke-dasharray="2 3"/>`);
  }
  opts.series.forEach((s, i) => {
    const color = s.color || PALETTE[i % PALETTE.length];
    let d = "";
    let pen = false;
    for (const [px, py] of s.points) {
      if (!Number.isFinite(px) || !Number.isFinite(py)) {
        pen = false;
        continue;
      }
      d += `${pen ? "L" : "M"}${f.x(px).toFixed(1)},${f.y(py).toFixed(1)}`;
      pen = true;
    }
    f.parts.push(`<path d="${d}" fill="none" stroke="${color}" stroke-width="2" ${s.dash ? `stroke-dasharray="${s.dash}"` : ""}/>`);
    f.parts.push(`<rect x="${f.m.l + 12}" y="${f.m.t + 10 + i * 18}" width="18" height="3" fill="${color}"/>`);
    f.parts.push(`<text x="${f.m.l + 36}" y="${f.m.t + 15 + i * 18}" font-size="12">${escapeHtml(s.name)}</text>`);
  });
  return f.open + f.parts.join("") + "</svg>";
}

/** A colour for EFH `v` on a scale whose middle is the criterion: greens below, oranges to reds above. */
function efhColor(v, criterion) {
  if (!Number.isFinite(v)) return "#bdbdbd";
  const t = Math.max(0, Math.min(1, v / (2 * criterion)));
  const stops = [
    [0, [26, 152, 80]],
    [0.35, [145, 207, 96]],
    [0.5, [254, 224, 139]],
    [0.7, [252, 141, 89]],
    [1, [165, 0, 38]],
  ];
  let i = 0;
  while (i < stops.length - 2 && t > stops[i + 1][0]) i++;
  const [ta, ca] = stops[i];
  const [tb, cb] = stops[i + 1];
  const u = (t - ta) / (tb - ta);
  return `rgb(${ca.map((c, k) => Math.round(c + (cb[k] - c) * u)).join(",")})`;
}

/**
 * A heat map of `z[j][i]` over the grid xs[i] × ys[j], with the contour z = level
 * drawn by marching squares (linear interpolation on each cell's edges).
 */
function heatMap(opts) {
  const { xs, ys, z, level } = opts;
  const half = (a, i) => (a.length > 1 ? (a[Math.min(i + 1, a.length - 1)] - a[Math.max(i - 1, 0)]) / (i === 0 || i === a.length - 1 ? 2 : 4) : 0.5);
  const f = frame({
    ...opts,
    grid: false,
    height: opts.height || 420,
    x: [xs[0] - half(xs, 0), xs[xs.length - 1] + half(xs, xs.length - 1)],
    y: [ys[0] - half(ys, 0), ys[ys.length - 1] + half(ys, ys.length - 1)],
  });
  const cells = [];
  ys.forEach((yv, j) => {
    xs.forEach((xv, i) => {
      const xa = f.x(xv - half(xs, i));
      const xb = f.x(xv + half(xs, i));
      const ya = f.y(yv + half(ys, j));
      const yb = f.y(yv - half(ys, j));
      const v = z[j][i];
      cells.push(
        `<rect x="${xa.toFixed(1)}" y="${ya.toFixed(1)}" width="${(xb - xa + 0.6).toFixed(1)}" height="${(yb - ya + 0.6).toFixed(1)}" fill="${efhColor(v, level)}"><title>${escapeHtml(
          `${opts.xlabel} ${fmt(xv, 2)}, ${opts.ylabel} ${fmt(yv, 2)}: EFH ${Number.isFinite(v) ? fmt(v, 2) + " m" : "no landing"}`,
        )}</title></rect>`,
      );
    });
  });
  // The first parts are the background; cells go under the grid lines and labels.
  f.parts.splice(1, 0, ...cells);
  let d = "";
  for (let j = 0; j + 1 < ys.length; j++) {
    for (let i = 0; i + 1 < xs.length; i++) {
      const c = [
        [xs[i], ys[j], z[j][i]],
        [xs[i + 1], ys[j], z[j][i + 1]],
        [xs[i + 1], ys[j + 1], z[j + 1][i + 1]],
        [xs[i], ys[j + 1], z[j + 1][i]],
      ];
      if (c.some((p) => !Number.isFinite(p[2]))) continue;
      const cross = [];
      for (let k = 0; k < 4; k++) {
        const a = c[k];
        const b = c[(k + 1) % 4];
        if (a[2] - level === 0 && b[2] - level === 0) continue;
        if ((a[2] - level) * (b[2] - level) <= 0 && a[2] !== b[2]) {
          const u = (level - a[2]) / (b[2] - a[2]);
          cross.push([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]);
        }
      }
      for (let k = 0; k + 1 < cross.length; k += 2) {
        d += `M${f.x(cross[k][0]).toFixed(1)},${f.y(cross[k][1]).toFixed(1)}L${f.x(cross[k + 1][0]).toFixed(1)},${f.y(cross[k + 1][1]).toFixed(1)}`;
      }
    }
  }
  f.parts.push(`<path d="${d}" fill="none" stroke="#000" stroke-width="2.5"/>`);
  return f.open + f.parts.join("") + "</svg>";
}

// ---------------------------------------------------------------- pages

const pages = {};

pages.design = function () {
  const form = $("#inputs");
  let terrain = null; // {name, text}
  let last = null; // {json, text, svg, inputs}
  const q = loadFromURL(form);
  if (q.has("start_height_m") && !q.has("approach_length_m")) setField(form, "start_by", "height");
  if ([...q.keys()].some((k) => $(`#advanced [name="${k}"]`))) $("#advanced").open = true;

  const startBy = () => $('input[name="start_by"]:checked', form).value;
  const syncStart = () => {
    for (const block of $$("[data-start]", form)) {
      const on = block.dataset.start === startBy();
      block.hidden = !on;
      $$("input", block).forEach((el) => (el.disabled = !on));
    }
    $$('[name="slope_deg"]', form).forEach((el) => (el.disabled = !!terrain));
  };
  syncStart();

  const inputs = () => {
    const i = collect(form);
    if (terrain) i.terrain_csv = terrain.text;
    return i;
  };

  const schedule = liveRunner(async (signal) => {
    const i = inputs();
    saveToURL(i);
    const [text, svg] = await Promise.all([post("/api/design", i, signal), post("/api/design/svg", i, signal)]);
    return () => {
      const json = JSON.parse(text);
      last = { json, text, svg, inputs: i };
      renderNumbers(json);
      renderWarnings(json.warnings);
      renderFigure($("#figure"), svg);
      const { rows, columns } = buildSheet(json, i.units === "ft");
      $("#build-sheet").innerHTML = tableHtml(rows, columns, 2, (r) => (r.part && /lip|knuckle|start|end|landmark/i.test(r.part) ? "landmark" : ""));
    };
  });

  bindForm(form, () => {
    syncStart();
    schedule();
  });
  bindFile($("#terrain_csv"), $("#terrain-drop"), (f) => {
    if (!f.text) {
      showError("The terrain must be a CSV file of x,y points.");
      return;
    }
    terrain = f;
    $("#terrain-name").textContent = `${f.name}: ${f.text.split("\n").filter((l) => l.trim()).length} lines`;
    $("#terrain-clear").hidden = false;
    syncStart();
    schedule(true);
  });
  $("#terrain-clear").addEventListener("click", () => {
    terrain = null;
    $("#terrain_csv").value = "";
    $("#terrain-name").textContent = "";
    $("#terrain-clear").hidden = true;
    syncStart();
    schedule(true);
  });
  $("#reset").addEventListener("click", () => {
    location.href = location.pathname;
  });

  $("#dl-json").addEventListener("click", () => last && download("jump.json", JSON.stringify(last.json, null, 2) + "\n", "application/json"));
  $("#dl-svg").addEventListener("click", () => last && download("jump.svg", last.svg, "image/svg+xml"));
  $("#dl-toml").addEventListener("click", () => last && download("jump.toml", tomlSpec(last.inputs, terrain), "application/toml"));
  $("#dl-sheet").addEventListener("click", async () => {
    if (!last) return;
    const ft = last.inputs.units === "ft";
    const name = ft ? "build-sheet-ft.csv" : "build-sheet.csv";
    // The CLI's own build sheet, where the command writes one (`--build-sheet`);
    // else the JSON's build sheet rows as CSV.
    if ((health.outputs?.design || []).includes("build-sheet")) {
      try {
        download(name, await post("/api/design/build-sheet", last.inputs), "text/csv");
      } catch (e) {
        showError(e.message);
      }
      return;
    }
    const { rows, columns } = buildSheet(last.json, ft);
    download(name, csvText(rows, columns, 3), "text/csv");
  });
  schedule(true);
};

/** The build sheet rows in the chosen unit, with the columns in a groomer's order. */
function buildSheet(json, ft) {
  const rows = (ft && json.build_sheet_ft) || json.build_sheet || [];
  const pref = ft
    ? ["station_along_slope_ft", "x_ft", "ground_y_ft", "surface_y_ft", "snow_depth_ft", "width_ft", "part"]
    : ["station_along_slope_m", "x_m", "ground_y_m", "surface_y_m", "snow_depth_m", "width_m", "part"];
  return { rows, columns: ordered(rows, pref) };
}

/** The TOML spec `parkjump design --spec` reads: the page's inputs, keys = flag names in snake_case. */
function tomlSpec(inputs, terrain) {
  const lists = ["friction_range", "cda_range_m2", "pop_range_m_s"];
  const lines = [
    "# parkjump design --spec jump.toml",
    "# Written by the parkjump design page; keys are the flag names of `parkjump design` in snake_case.",
  ];
  if (inputs.units === "ft") lines.push("# Build sheet in feet: parkjump design --spec jump.toml --units ft");
  if (terrain) lines.push(`# The terrain is the file uploaded to the page: keep it beside this spec as ${terrain.name}.`);
  for (const [k, v] of Object.entries(inputs)) {
    if (k === "units") continue;
    if (k === "terrain_csv") {
      lines.push(`terrain = ${JSON.stringify(terrain.name)}`);
    } else if (lists.includes(k) && typeof v === "string") {
      lines.push(`${k} = [${v.split(",").map((s) => s.trim()).join(", ")}]`);
    } else if (typeof v === "number" || typeof v === "boolean") {
      lines.push(`${k} = ${v}`);
    } else {
      lines.push(`${k} = ${JSON.stringify(v)}`);
    }
  }
  return lines.join("\n") + "\n";
}

pages.analyze = function () {
  const form = $("#inputs");
  let survey = null; // {name, text | base64}
  let last = null;
  loadFromURL(form);
  const inputs = () => {
    const i = collect(form);
    if (survey && survey.text !== undefined) i.survey_csv = survey.text;
    if (survey && survey.base64 !== undefined) i.survey_xlsx = survey.base64;
    return i;
  };
  const schedule = liveRunner(async (signal) => {
    const i = inputs();
    saveToURL(collect(form));
    const [text, svg] = await Promise.all([post("/api/analyze", i, signal), post("/api/analyze/svg", i, signal)]);
    return () => {
      const json = JSON.parse(text);
      last = { json, svg, inputs: i };
      renderNumbers(json);
      renderWarnings(json.warnings);
      renderFigure($("#figure"), svg);
      const rows = json.stations || [];
      const cols = ordered(rows, ["x_m", "y_m", "takeoff_speed_m_s", "efh_m", "energy_bound_m", "impact_speed_m_s", "landing_angle_deg", "flight_time_s", "reason"]);
      const crit = json.criterion_m ?? 1.5;
      $("#stations").innerHTML = tableHtml(rows, cols, 2, (r) => (r.efh_m > crit ? "over" : ""));
    };
  });
  bindForm(form, () => survey && schedule());
  const loaded = (f) => {
    survey = f;
    $("#survey-name").textContent = f.name;
    schedule(true);
  };
  bindFile($("#survey"), $("#survey-drop"), loaded);
  $("#example").addEventListener("click", async () => {
    const text = await (await fetch("/assets/example-survey.csv")).text();
    loaded({ name: "survey-tabletop.csv (example)", text });
  });
  $("#dl-json").addEventListener("click", () => last && download("analysis.json", JSON.stringify(last.json, null, 2) + "\n", "application/json"));
  $("#dl-svg").addEventListener("click", () => last && download("analysis.svg", last.svg, "image/svg+xml"));
  $("#dl-csv").addEventListener("click", async () => {
    if (!last) return;
    try {
      download("stations.csv", await post("/api/analyze/csv", last.inputs), "text/csv");
    } catch (e) {
      showError(e.message);
    }
  });
};

pages.tabletop = function () {
  const form = $("#inputs");
  let last = null;
  const q = loadFromURL(form);
  if (q.toString() && !q.has("approach_deg")) $("#study").checked = false;
  const syncStudy = () => {
    const on = $("#study").checked;
    $$("#study-fields input").forEach((el) => (el.disabled = !on));
    $("#study-card").hidden = !on;
  };
  syncStudy();
  const schedule = liveRunner(async (signal) => {
    const i = collect(form);
    saveToURL(i);
    const [text, svg] = await Promise.all([post("/api/tabletop", i, signal), post("/api/tabletop/svg", i, signal)]);
    return () => {
      const json = JSON.parse(text);
      last = { json, svg, inputs: i };
      renderNumbers(json);
      renderWarnings(json.warnings);
      renderFigure($("#figure"), svg);
      renderStudy(json);
    };
  }, 150);
  bindForm(form, () => {
    syncStudy();
    schedule();
  });
  $("#dl-json").addEventListener("click", () => last && download("tabletop.json", JSON.stringify(last.json, null, 2) + "\n", "application/json"));
  $("#dl-svg").addEventListener("click", () => last && download("tabletop.svg", last.svg, "image/svg+xml"));
  $("#dl-csv").addEventListener("click", async () => {
    if (!last) return;
    try {
      download("tabletop-stations.csv", await post("/api/tabletop/csv", last.inputs), "text/csv");
    } catch (e) {
      showError(e.message);
    }
  });
  schedule(true);
};

function renderStudy(json) {
  const s = json.approach_study;
  const box = $("#study-figure");
  if (!s || !s.curves) {
    box.innerHTML = "";
    $("#approach-message").textContent = "";
    return;
  }
  const series = s.curves.map((c, k) => ({
    name: `μ = ${fmt(c.friction, 3)}`,
    color: PALETTE[k % PALETTE.length],
    points: (c.grid || []).map((g) => [g.approach_length_m, g.outcome === "jump" ? g.landing_efh_m : NaN]),
  }));
  const vlines = s.curves.flatMap((c, k) => [
    { at: c.approach_to_clear_knuckle_m, color: PALETTE[k % PALETTE.length] },
    { at: c.approach_radial_limit_m, color: PALETTE[k % PALETTE.length] },
  ]);
  box.innerHTML = lineChart({
    series,
    hlines: [{ at: s.criterion_m, label: `${s.criterion_m} m criterion`, color: "#000" }],
    vlines,
    xlabel: "approach length along the slope (m)",
    ylabel: "EFH of the landing (m)",
  });
  $("#approach-message").textContent =
    (json.approach_message || "") + " Dotted lines: for each friction, the approach that just clears the knuckle and the one at the radial limit.";
}

pages.sweep = function () {
  const form = $("#inputs");
  let last = null;
  loadFromURL(form);
  const schedule = liveRunner(async (signal) => {
    const i = collect(form);
    saveToURL(i);
    const text = await post("/api/sweep", i, signal);
    return () => {
      const json = JSON.parse(text);
      const map = sweepMap(json);
      last = { json, inputs: i, svg: map.svg };
      renderNumbers(json);
      renderWarnings(json.warnings);
      $("#figure").innerHTML = map.svg;
      $("#map-axes").textContent = map.note;
      $("#map-legend").innerHTML =
        `<span><span class="swatch" style="background:linear-gradient(90deg,${[0, 0.5, 1, 1.5, 2].map((t) => efhColor(t * map.level, map.level)).join(",")})"></span>EFH 0 → ${fmt(2 * map.level, 1)} m</span>` +
        `<span><span class="swatch" style="background:#000;height:3px"></span>${fmt(map.level, 2)} m criterion</span><span><span class="swatch" style="background:#bdbdbd"></span>no landing</span>`;
    };
  }, 250);
  bindForm(form, () => schedule());
  $("#run").addEventListener("click", () => schedule(true));
  $("#dl-json").addEventListener("click", () => last && download("sweep.json", JSON.stringify(last.json, null, 2) + "\n", "application/json"));
  $("#dl-svg").addEventListener("click", () => last && download("sweep-map.svg", last.svg, "image/svg+xml"));
  $("#dl-csv").addEventListener("click", async () => {
    if (!last) return;
    try {
      download("sweep.csv", await post("/api/sweep/csv", last.inputs), "text/csv");
    } catch (e) {
      showError(e.message);
    }
  });
  schedule(true);
};

/**
 * The sweep as a map: the two first varying quantities (takeoff speed, pop,
 * friction, …) as axes; over any further varying quantity, the worst (largest) EFH.
 */
function sweepMap(json) {
  const cases = json.cases || [];
  const level = json.summary?.criterion_m ?? 1.5;
  const dims = [
    ["takeoff speed (m/s)", (c) => c.takeoff_speed_m_s],
    ["pop (m/s)", (c) => c.pop_m_s],
    ["friction μ", (c) => c.conditions?.friction],
    ["drag area (m²)", (c) => c.conditions?.cda_m2],
    ["air density (kg/m³)", (c) => c.conditions?.air_density_kg_m3],
    ["wind (m/s)", (c) => c.conditions?.wind_x_m_s],
    ["mass (kg)", (c) => c.conditions?.mass_kg],
    ["lift/drag", (c) => c.conditions?.lift_drag_ratio],
  ];
  const values = (get) => [...new Set(cases.map(get).filter((v) => v !== undefined && v !== null))].sort((a, b) => a - b);
  const varying = dims.filter(([, get]) => values(get).length > 1);
  // Whole-jump sweeps: the takeoff speed follows the friction, so map pop against friction.
  let axes = varying.slice(0, 2);
  if (axes.length === 2 && axes[0][0].startsWith("takeoff speed") && varying.some(([n]) => n.startsWith("friction"))) {
    axes = varying.filter(([n]) => !n.startsWith("takeoff speed")).slice(0, 2);
  }
  while (axes.length < 2) axes.push(dims.find((d) => !axes.includes(d)));
  const [[xl, xg], [yl, yg]] = axes;
  const xs = values(xg);
  const ys = values(yg);
  const z = ys.map(() => xs.map(() => NaN));
  for (const c of cases) {
    const i = xs.indexOf(xg(c));
    const j = ys.indexOf(yg(c));
    if (i < 0 || j < 0 || !Number.isFinite(c.efh_m)) continue;
    z[j][i] = Number.isFinite(z[j][i]) ? Math.max(z[j][i], c.efh_m) : c.efh_m;
  }
  const others = varying.filter((d) => !axes.includes(d)).map(([n]) => n);
  const note = `${yl} against ${xl}` + (others.length ? `; worst case over ${others.join(", ")}` : "");
  if (!xs.length || !ys.length) return { svg: "<p class='muted'>No case landed.</p>", note, level };
  return { svg: heatMap({ xs, ys, z, level, xlabel: xl, ylabel: yl }), note, level };
}

/** The server's `/api/health`: its version and the files each command can write. */
let health = {};

document.addEventListener("DOMContentLoaded", async () => {
  const page = document.body.dataset.page;
  try {
    health = await (await fetch("/api/health")).json();
    $("#version").textContent = health.parkjump_version || "";
  } catch (_) {
    /* the page still works; downloads fall back to the JSON */
  }
  if (pages[page]) pages[page]();
});
