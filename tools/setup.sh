#!/usr/bin/env bash
# Installs the Debian packages draco_iwavelet builds and tests with, when any is missing, and the npm
# packages of the glTF checker (tools/gltf_check) when they are missing or older than its lock file.
# Safe to run repeatedly; it does nothing when everything is present.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libdraco-dev draco libeigen3-dev
          libtinygltf-dev nlohmann-json3-dev googletest libgtest-dev libbenchmark-dev libcgal-dev
          libmeshoptimizer-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from elsewhere than Debian (a nodejs that bundles npm): ask for the commands, and
# install Debian's packages only for what is absent.
command -v node > /dev/null || missing+=(nodejs)
command -v npm > /dev/null || missing+=(npm)

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update
  "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

# npm writes node_modules/.package-lock.json on every install: older than the lock means the lock
# changed since (a pull), so reinstall exactly what the lock pins.
installed=tools/gltf_check/node_modules/.package-lock.json
if [ ! -f "$installed" ] || [ tools/gltf_check/package-lock.json -nt "$installed" ]; then
  echo "setup: installing tools/gltf_check's npm packages"
  npm ci --no-audit --no-fund --loglevel=error --prefix tools/gltf_check > /dev/null  # errors stay on stderr
fi
