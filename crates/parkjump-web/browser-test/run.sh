#!/usr/bin/env bash
# The browser test of `parkjump serve`: installs Debian's chromium and the
# pinned playwright-core when missing, starts the release binary on a free
# loopback port, drives the pages (test.mjs), and stops the server.
# Screenshots and downloads land in target/browser/.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
cd "$root"

if ! command -v chromium >/dev/null 2>&1; then
  apt-get update -qq && apt-get install -y -qq chromium >/dev/null
fi
if [ ! -d "$here/node_modules/playwright-core" ]; then
  (cd "$here" && npm ci --no-audit --no-fund)
fi
cargo build --release --bin parkjump
bin="$root/target/release/parkjump"
out="$root/target/browser"
rm -rf "$out" && mkdir -p "$out"

"$bin" serve --port 0 >"$out/server.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  grep -q '^listening on ' "$out/server.log" && break
  sleep 0.1
done
url="$(sed -n 's/^listening on //p' "$out/server.log" | head -n 1)"
[ -n "$url" ] || { echo "parkjump serve did not start:"; cat "$out/server.log"; exit 1; }
echo "parkjump serve at $url"

BASE_URL="$url" PARKJUMP="$bin" OUT="$out" SURVEY="$root/examples/survey-tabletop.csv" node "$here/test.mjs"
