#!/usr/bin/env bash
# Renders a report in headless Chromium and checks that every image loaded.
# usage: tests/report_browser.sh REPORT.html [SCREENSHOT.png]
#
# The report carries a small script that sets <body data-images-ok="yes: N">
# once every <img> is complete with a natural width > 0 ("no: ..." when one
# failed). This script dumps the DOM after load, checks that mark and that N
# is the number of <img> in the file, then takes a 1200 x 3000 screenshot
# (default: REPORT.png beside the report). Chromium is installed with apt-get
# when missing and running as root. Exit 0 when all is well, 1 otherwise.
set -euo pipefail

if [ $# -lt 1 ] || [ ! -f "$1" ]; then
  echo "usage: $0 REPORT.html [SCREENSHOT.png]" >&2
  exit 1
fi
html=$(realpath "$1")
shot=${2:-${html%.html}.png}

find_browser() {
  for b in chromium chromium-browser google-chrome; do
    if command -v "$b" >/dev/null 2>&1; then command -v "$b"; return 0; fi
  done
  return 1
}

if ! browser=$(find_browser); then
  if [ "$(id -u)" = 0 ]; then
    echo "report_browser: installing chromium"
    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium
    browser=$(find_browser)
  else
    echo "report_browser: chromium is missing. Run:  sudo apt-get install -y chromium" >&2
    exit 1
  fi
fi

profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$profile" --virtual-time-budget=15000)

dom=$("$browser" "${flags[@]}" --dump-dom "file://$html" 2>/dev/null)
mark=$(grep -o 'data-images-ok="[^"]*"' <<<"$dom" | head -n 1 || true)
want=$(grep -o '<img ' "$html" | wc -l)
if [ -z "$mark" ]; then
  echo "report_browser: FAIL: the page did not report on its images (script did not run)" >&2
  exit 1
fi
if [ "$mark" != "data-images-ok=\"yes: $want\"" ]; then
  echo "report_browser: FAIL: $mark, the file has $want images" >&2
  exit 1
fi

"$browser" "${flags[@]}" --screenshot="$shot" --window-size=1200,3000 "file://$html" \
  >/dev/null 2>&1
if [ ! -s "$shot" ]; then
  echo "report_browser: FAIL: no screenshot written to $shot" >&2
  exit 1
fi
echo "report_browser: ok: $want of $want images loaded; screenshot $shot"
