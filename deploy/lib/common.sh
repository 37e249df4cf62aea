# Shared by deploy/run.sh and tests/run.sh: install what is missing, configure, build.
# Sourced, not run. Everything lands in build/ (incremental).

HELI_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# Debian 12 packages the build and the plots need (no downloads at build time, nothing vendored).
HELI_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev clang-format git
  # Fast DDS 2.9.1 (services); fastddsgen is a Java program whose package depends on no JRE.
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  # deploy/security/make_pki.sh: the DDS-Security certificates and signed documents
  openssl
  python3 python3-matplotlib python3-numpy
  # deploy/compose/: validated by docker-compose (Debian's 1.29) in deploy.compose_config
  docker-compose
)
# Only the tests need these: deploy.compose_run runs the compose files for real with podman (runc:
# crun fails on these machines' hybrid cgroups) on a base image made by debootstrap.
# deploy.multihost: network namespaces, tc, an iptables packet counter, fuser (psmisc).
HELI_TEST_PACKAGES=(podman runc debootstrap iproute2 iptables psmisc)

heli_log() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }

heli_ensure_packages() {
  local missing=()
  local p
  for p in "${HELI_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  local cmd="apt-get install -y --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "Missing Debian packages. Run as root:" >&2
    echo "  apt-get update && $cmd" >&2
    exit 1
  fi
  heli_log "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# heli_build BUILD_DIR [extra cmake args...]
heli_build() {
  local dir="$1"
  shift
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    heli_log "configuring $dir"
    cmake -S "$HELI_ROOT" -B "$dir" -G Ninja "$@" >/dev/null
  elif [ $# -gt 0 ]; then
    cmake -S "$HELI_ROOT" -B "$dir" "$@" >/dev/null
  fi
  heli_log "building $dir"
  cmake --build "$dir" -j "$(nproc)"
}
