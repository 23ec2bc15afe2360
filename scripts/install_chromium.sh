#!/usr/bin/env bash
# Debian's headless-capable Chromium for the HTML report's browser test (tests/test_html_report.py),
# installed with apt-get as root.  Does nothing when a Chromium is already on PATH; says why and
# exits 0 without root or apt-get (the browser test then skips with its reason).
set -euo pipefail
for binary in chromium chromium-browser google-chrome; do
  command -v "$binary" >/dev/null && exit 0
done
command -v apt-get >/dev/null || { echo "chromium: not installed (no apt-get)"; exit 0; }
[ "$(id -u)" = 0 ] || { echo "chromium: not installed (apt-get needs root)"; exit 0; }
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# with a colour-emoji font: the report marks verdicts with ✅ ❌ ❔, drawn as empty boxes without one
apt-get install -y -qq --no-install-recommends chromium fonts-noto-color-emoji >/dev/null
echo "chromium: $(chromium --version)"
