// Load check of `parkjump serve` (a benchmark script, not a test): many
// concurrent design requests on loopback; reports errors and latency
// percentiles. Run by load-check.sh, which starts the release server.
//
//   BASE_URL     the server (must be 127.0.0.1 or localhost)
//   REQUESTS     total requests       [default 2000]
//   CONCURRENCY  requests in flight   [default 32]
import assert from "node:assert/strict";
import os from "node:os";

const BASE = process.env.BASE_URL;
assert.match(BASE || "", /^http:\/\/(127\.0\.0\.1|localhost):\d+$/, "BASE_URL must be a loopback address");
const REQUESTS = Number(process.env.REQUESTS || 2000);
const CONCURRENCY = Number(process.env.CONCURRENCY || 32);

// The design page's inputs while a slider is dragged: slopes 10–20°, takeoffs 15–30°.
function inputs(i) {
  return { slope_deg: 10 + (i % 21) * 0.5, takeoff_deg: 15 + (i % 7) * 2.5, efh_m: 1, approach_length_m: 60 + (i % 5) * 10 };
}

const latencies = [];
const failures = {};
let firstFailure = null;
let next = 0;
async function worker() {
  while (next < REQUESTS) {
    const i = next++;
    const t0 = performance.now();
    try {
      const r = await fetch(BASE + "/api/design", {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body: JSON.stringify(inputs(i)),
      });
      const body = await r.text();
      if (r.status !== 200 || !body.includes("design_speed_m_s")) {
        failures[r.status] = (failures[r.status] || 0) + 1;
        if (!firstFailure) firstFailure = `${JSON.stringify(inputs(i))}: ${body}`;
      }
    } catch (e) {
      failures[e.message] = (failures[e.message] || 0) + 1;
    }
    latencies.push(performance.now() - t0);
  }
}

const start = performance.now();
await Promise.all(Array.from({ length: CONCURRENCY }, worker));
const wall = (performance.now() - start) / 1000;
latencies.sort((a, b) => a - b);
const p = (q) => latencies[Math.min(latencies.length - 1, Math.floor(q * latencies.length))].toFixed(1);
const errors = Object.values(failures).reduce((a, b) => a + b, 0);
console.log(`machine: ${os.cpus().length} × ${os.cpus()[0]?.model ?? "cpu"}, node ${process.version}`);
console.log(`${REQUESTS} POST /api/design, ${CONCURRENCY} in flight, ${wall.toFixed(2)} s: ${(REQUESTS / wall).toFixed(0)} requests/s`);
console.log(`latency ms: p50 ${p(0.5)}, p90 ${p(0.9)}, p99 ${p(0.99)}, max ${latencies[latencies.length - 1].toFixed(1)}`);
console.log(`errors: ${errors}${errors ? " " + JSON.stringify(failures) + "; first: " + firstFailure : ""}`);
process.exit(errors ? 1 : 0);
