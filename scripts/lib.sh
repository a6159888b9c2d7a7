# Shared by scripts/run and scripts/test: installs the Debian packages SwarmStation needs (only
# those missing), then configures and builds. Sourced, not run.

SWARM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Debian 12 packages (docs/building.md says what each is for).
SWARM_PACKAGES=(
    build-essential cmake ninja-build pkg-config
    qt6-base-dev qt6-base-dev-tools qt6-qpa-plugins qt6-svg-dev
    libqcustomplot-dev libeigen3-dev libusb-1.0-0-dev libsqlite3-dev sqlite3 zlib1g-dev
    coinor-libipopt-dev libyaml-cpp-dev
    xvfb xauth poppler-utils
)

swarm_log() { printf '\033[1m==> %s\033[0m\n' "$*"; }

swarm_install_packages() {
    local missing=()
    for p in "${SWARM_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    swarm_log "Installing Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# swarm_build DIR [cmake options...]: configures (a no-op when nothing changed), then builds
# everything incrementally. SWARM_BUILD_TARGET=name builds only that target.
# Unity builds (CMake joins up to 8 .cpp files of a target into one translation unit): most of a
# build's time is parsing Qt and Eigen headers again for every file, and CI has two cores; they beat
# precompiled headers (docs/building.md).
swarm_build() {
    local dir="$1"; shift
    swarm_log "Configuring $dir"
    cmake -S "$SWARM_ROOT" -B "$dir" -G Ninja -DCMAKE_UNITY_BUILD=ON -DSWARM_PRECOMPILE_HEADERS=OFF "$@" >/dev/null
    swarm_log "Building $dir${SWARM_BUILD_TARGET:+ (target $SWARM_BUILD_TARGET)}"
    cmake --build "$dir" -j"$(nproc)" ${SWARM_BUILD_TARGET:+--target "$SWARM_BUILD_TARGET"}
}
