#!/usr/bin/env bash
# Load check of `parkjump serve` on loopback (a benchmark, not part of CI):
#   crates/parkjump-web/browser-test/load-check.sh [REQUESTS] [CONCURRENCY]
# Starts the release binary on a free 127.0.0.1 port, fires the requests,
# prints errors and latency percentiles (copy them into BENCHMARKS.md), stops it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
cd "$root"
cargo build --release --bin parkjump
log="$(mktemp)"
"$root/target/release/parkjump" serve --host 127.0.0.1 --port 0 >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 100); do
  grep -q '^listening on ' "$log" && break
  sleep 0.1
done
url="$(sed -n 's/^listening on //p' "$log" | head -n 1)"
[ -n "$url" ] || { cat "$log"; exit 1; }
BASE_URL="$url" REQUESTS="${1:-2000}" CONCURRENCY="${2:-32}" node "$here/load-check.mjs"
