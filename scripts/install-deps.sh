#!/usr/bin/env bash
# Installs every build, run and test dependency of whitted from Debian 12's
# own packages. Safe to run again; uses sudo when not root.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
pkgs=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev libpng-dev libopenexr-dev libopenimageio-dev openimageio-tools
  libimgui-dev python3-glad nlohmann-json3-dev libcli11-dev
  libgtest-dev
  libegl-dev libegl1-mesa-dev libgl1-mesa-dev libgl1-mesa-dri libosmesa6-dev
  xvfb xauth
  fonts-dejavu-core
  clang-14 libclang-rt-14-dev
  libcpp-httplib-dev chromium
)
# whitted serve's page is bundled at build time by esbuild (npm ci from
# app/web/package-lock.json) and tested in headless Chromium: Node and npm
# from Debian, unless a Node with its npm is already installed (NodeSource's
# nodejs brings its own npm and conflicts with Debian's).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  pkgs+=(nodejs npm)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
