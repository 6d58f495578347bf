#!/usr/bin/env bash
# Installs the Debian 12 packages kyvadlo needs to build, test and render.
# Run as root (or with sudo available). Idempotent: already-installed packages are skipped.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libboost-dev libfmt-dev libcli11-dev doctest-dev
  libcairo2-dev libpango1.0-dev libtomlplusplus-dev libpng-dev libfontconfig-dev
  fonts-cmu fonts-dejavu-core
  poppler-utils librsvg2-bin librsvg2-dev libpoppler-glib-dev
  libavcodec-dev libavformat-dev libavutil-dev ffmpeg libwebp-dev zlib1g-dev
  python3 python3-numpy bc time
  clang libclang-rt-14-dev valgrind parallel
  munge slurmctld slurmd slurm-client
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
