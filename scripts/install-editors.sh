#!/usr/bin/env bash
# Installs what `make editors-test` runs, from Debian's packages, where it is missing: Neovim,
# Emacs and Eglot (a package on Emacs 28, built into Emacs 29 and later). Needs root and apt-get.
set -euo pipefail

missing_packages=()
command -v nvim >/dev/null || missing_packages+=(neovim)
if ! command -v emacs >/dev/null; then
  missing_packages+=(emacs-nox elpa-eglot)
elif ! emacs --batch -Q --eval "(require 'eglot)" >/dev/null 2>&1 &&
  ! dpkg -s elpa-eglot >/dev/null 2>&1; then
  missing_packages+=(elpa-eglot)
fi

if [ ${#missing_packages[@]} = 0 ]; then
  echo "install-editors: nvim, emacs and eglot already installed"
  exit 0
fi
echo "install-editors: installing ${missing_packages[*]}"
# No terminal on CI: apt must not stop to ask anything.
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing_packages[@]}" >/dev/null
