#!/usr/bin/env bash
# Installs the Debian packages the project builds and tests with. Idempotent: a
# package already installed is skipped, and apt is not touched at all when nothing
# is missing. Runs as root (CI, containers) or through sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  fastddsgen libfastrtps-dev libfastcdr-dev
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev
  libopencv-dev
  ffmpeg  # ffprobe checks the episode videos (tests/integration/video_cli_test.sh)
  libzstd-dev liblz4-dev zlib1g-dev
  libssl-dev  # DDS Security: keystores (common/keystore) and enclave checks (common/dds)
  libgtest-dev libgmock-dev
  gmt gmt-gshhg-full libgdal-dev
  libopenmpi-dev openmpi-bin
  iproute2 fastdds-tools
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js runs the third-party MCAP reader check. A machine may already have a
# newer Node.js from elsewhere (whose nodejs package conflicts with Debian's npm):
# take Debian's only where the commands are missing.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install_deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
