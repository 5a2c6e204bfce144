#!/usr/bin/env bash
# Headless Chromium and its WebDriver for the report's browser test (Debian packages
# chromium and chromium-driver: /usr/bin/chromium, /usr/bin/chromedriver).
#   scripts/install_chromium.sh     installs them if /usr/bin/chromium or /usr/bin/chromedriver is missing
set -euo pipefail
if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; then
    exit 0
fi
echo "installing Chromium (Debian packages chromium chromium-driver)" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >&2 && apt-get install -y -qq --no-install-recommends chromium chromium-driver >&2
