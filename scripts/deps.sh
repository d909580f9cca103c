#!/usr/bin/env bash
# Installs the Debian packages softgl's tests need, if any is missing (idempotent, quiet
# when all are there). The tests compile C programs against the system Mesa/freeglut
# headers (the ABI contract), so those headers must be present. The window tests open
# real windows on a private Xvfb and drive them with xdotool, reading them back with xwd;
# the window backend (winit + softbuffer) loads the X11 libraries below at run time. The
# Wayland tests run a private headless Weston. The OSMesa tests compare with Mesa's own
# OSMesa (libosmesa6-dev); the install tests build a CMake project and a pkg-config one.
# tests/fonts.rs runs scripts/gen_fonts.py (python3) against freeglut's library.
#   scripts/deps.sh            the packages the tests need
#   scripts/deps.sh --reference  also what scripts/mesa-reference/render.sh needs
set -euo pipefail
pkgs=(gcc g++ binutils mesa-common-dev libgl1-mesa-dev freeglut3-dev libglu1-mesa-dev
  xvfb xauth xdotool x11-apps weston libosmesa6-dev cmake make pkg-config python3
  libx11-6 libx11-xcb1 libxcb1 libxcursor1 libxi6 libxkbcommon0 libxkbcommon-x11-0)
if [[ "${1:-}" == "--reference" ]]; then
  pkgs+=(libgl1-mesa-dri python3-numpy time)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
echo "scripts/deps.sh: installing ${missing[*]}" >&2
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
