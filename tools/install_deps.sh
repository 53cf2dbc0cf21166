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
  gdal-bin  # ogr2ogr writes the test charts of tests/integration/chart_import_cli_test.sh
  libopenmpi-dev openmpi-bin
  iproute2 fastdds-tools
  libxml2-utils  # xmllint checks the GPX routes against the GPX 1.1 schema (tests/integration/gpx_schema_test.sh)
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
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} Debian packages present"
else
  echo "install_deps: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "install_deps: done"
fi

# The GPX 1.1 schema (Topografix) that the tests check our routes against. Debian ships it
# only inside applications; this takes the one file from the pytrainer package, downloaded
# and unpacked but not installed (none of its dependencies are needed).
gpx_schema=/usr/local/share/usv-planning/gpx-1.1.xsd
if [ ! -s "$gpx_schema" ]; then
  tmp="$(mktemp -d)"  # as root, apt downloads into it unsandboxed (its warning is silenced)
  ( cd "$tmp" && { apt-get download -qq pytrainer 2>/dev/null ||
                   { "${sudo_cmd[@]}" apt-get update -qq && apt-get download -qq pytrainer; }; } ) &&
    dpkg-deb -x "$tmp"/pytrainer_*.deb "$tmp/x" &&
    "${sudo_cmd[@]}" install -D -m 644 "$tmp/x/usr/share/pytrainer/schemas/Topografix_gpx11.xsd" "$gpx_schema" &&
    echo "install_deps: GPX 1.1 schema in $gpx_schema"
  rm -rf "$tmp"
  [ -s "$gpx_schema" ] || { echo "install_deps: could not get the GPX 1.1 schema (package pytrainer)" >&2; exit 1; }
fi
