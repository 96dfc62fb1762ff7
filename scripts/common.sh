# Shared by scripts/run.sh and scripts/test.sh: installs what is missing and builds.
# Debian 12 packages the build, the tests and the benchmarks need.
SIGNWRIGHT_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libglm-dev nlohmann-json3-dev libboost-dev libsqlite3-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libpq-dev postgresql
  qt6-base-dev libqt6opengl6-dev libepoxy-dev libegl-dev libgl-dev libgles-dev libgl1-mesa-dri libegl-mesa0
  libpng-dev libfreetype-dev
  libhidapi-dev libusb-1.0-0-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg libtinygltf-dev
  xvfb xauth qt6-tools-dev qt6-l10n-tools qt6-tools-dev-tools
  clang-14 libclang-rt-14-dev
)
# node and npm install the Sutton SignWriting fonts at build time; a machine that has node from
# elsewhere (its own npm included) keeps it, so they are checked by command, not by package.
SIGNWRIGHT_COMMAND_PACKAGES=("npm:nodejs npm")

signwright_install_packages() {
  local missing=()
  for pkg in "${SIGNWRIGHT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  for entry in "${SIGNWRIGHT_COMMAND_PACKAGES[@]}"; do
    if ! command -v "${entry%%:*}" >/dev/null 2>&1; then
      local -a packages
      read -r -a packages <<< "${entry#*:}"
      missing+=("${packages[@]}")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "signwright: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

signwright_build() {
  local preset="$1"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$(nproc)"
}
