#!/usr/bin/env bash
# Installs the Debian 12 packages subpix needs (both build modes), and those given as arguments
# (e.g. python3-pip python3-venv for scripts/build_wheel.sh). Idempotent.
set -euo pipefail
PKGS=(build-essential cmake ninja-build ccache pkg-config git xz-utils dpkg-dev
      libopencv-dev libeigen3-dev libgtest-dev
      python3-dev python3-numpy python3-pytest
      libjpeg-dev libpng-dev zlib1g-dev "$@")
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  echo "[subpix] installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
