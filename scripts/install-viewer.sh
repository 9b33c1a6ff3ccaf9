#!/usr/bin/env bash
# Installs what the 3-D viewer's test (tests/viewer.rs) drives: Debian's Chromium, headless, where
# it is missing. Its npm packages (playwright-core among them) come from `make viewer`. Needs root
# and apt-get.
set -euo pipefail

if command -v chromium >/dev/null; then
  echo "install-viewer: chromium already installed"
  exit 0
fi
echo "install-viewer: installing chromium"
# No terminal on CI: apt must not stop to ask anything.
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends chromium >/dev/null
