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
    clang libclang-rt-14-dev clang-format git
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
    cmake -S "$SWARM_ROOT" -B "$dir" -G Ninja -DCMAKE_UNITY_BUILD=ON "$@" >/dev/null
    swarm_log "Building $dir${SWARM_BUILD_TARGET:+ (target $SWARM_BUILD_TARGET)}"
    cmake --build "$dir" -j"$(nproc)" ${SWARM_BUILD_TARGET:+--target "$SWARM_BUILD_TARGET"}
}

# The sanitizer build, build-asan/ (docs/building.md): clang, a Debug build at -O1 so that every
# assert and Q_ASSERT runs, AddressSanitizer + UndefinedBehaviorSanitizer, and the fuzz targets of
# tests/fuzz as executables of the same build. Builds swarm_sanitized_tests, or the target given.
# A build-asan/ configured by an older scripts/test with g++ is started afresh: CMake cannot
# change the compiler of a configured tree.
swarm_build_sanitized() {
    local cache="$SWARM_ROOT/build-asan/CMakeCache.txt"
    if [ -f "$cache" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$cache"; then
        rm -rf "$SWARM_ROOT/build-asan"
    fi
    SWARM_BUILD_TARGET="${1:-swarm_sanitized_tests}" swarm_build "$SWARM_ROOT/build-asan" \
        -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DSWARM_SANITIZE=ON
}

# swarm_fuzz TARGET CORPUS [libFuzzer options...]: runs build-asan/bin/TARGET (tests/fuzz) on its
# checked-in seeds; the inputs it finds go to the folder CORPUS (never into the source tree). A
# crash, leak or timeout writes its input to build-asan/fuzz/TARGET/ and fails.
swarm_fuzz() {
    local target="$1" corpus="$2"; shift 2
    local work="$SWARM_ROOT/build-asan/fuzz/$target"
    mkdir -p "$work" "$corpus"
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        QT_QPA_PLATFORM=offscreen SWARMSTATION_TOC_CACHE=off \
        "$SWARM_ROOT/build-asan/bin/$target" -artifact_prefix="$work/" -print_final_stats=1 "$@" \
        "$corpus" "$SWARM_ROOT/tests/fuzz/corpus/$target"
}

# The fuzz targets of tests/fuzz, one name a line.
swarm_fuzz_targets() {
    find "$SWARM_ROOT/tests/fuzz" -maxdepth 1 -name 'fuzz_*.cpp' -printf '%f\n' | sed 's/\.cpp$//' | sort
}
