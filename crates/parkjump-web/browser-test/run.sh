#!/usr/bin/env bash
# The browser test of `parkjump serve`: installs Debian's chromium, poppler's
# pdftoppm and the pinned playwright-core when missing, starts the release
# binary on a free loopback port, drives the pages (test.mjs), and stops the
# server. Then the print test (print.mjs): `report design` and `report analyze`
# printed to PDF at A4 and Letter, nothing cut off; each PDF page rendered to
# PNG. Screenshots, downloads, PDFs and page images land in target/browser/.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
cd "$root"

missing=()
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
command -v pdftoppm >/dev/null 2>&1 || missing+=(poppler-utils)
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq && apt-get install -y -qq "${missing[@]}" >/dev/null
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

# The reports printed to PDF (A4 and Letter), each page rendered to PNG to look at.
"$bin" report design --out "$out/report-design.html" >/dev/null
"$bin" report analyze "$root/examples/survey-tabletop.csv" --takeoff-deg 20 --out "$out/report-analyze.html" >/dev/null 2>&1
REPORTS="$out/report-design.html:$out/report-analyze.html" OUT="$out" node "$here/print.mjs"
for pdf in "$out"/report-*.pdf; do
  pdftoppm -r 60 -png "$pdf" "${pdf%.pdf}-page"
done
echo "report pages: $(ls "$out"/report-*-page-*.png | wc -l) PNGs in $out"
