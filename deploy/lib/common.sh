# Shared by deploy/run.sh and tests/run.sh: install what is missing, configure, build.
# Sourced, not run. Everything lands in build/ (incremental).

HELI_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# Debian 12 packages the build and the plots need (no downloads at build time, nothing vendored).
HELI_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev clang-format git
  # recording.mcap's chunks (zstd)
  libzstd-dev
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
# integration.tools.mcap_read: node runs the MCAP project's own reader (npm: @mcap/core); npm is
# asked for only once nodejs is there (heli_node_modules), since some nodejs packages bring it.
HELI_TEST_PACKAGES=(podman runc debootstrap iproute2 iptables psmisc nodejs)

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

# heli_progress LOG: reads the build's output, appends it to LOG and shows its progress on
# stderr: one line rewritten in place on a terminal, a line per tenth of the steps otherwise.
heli_progress() {
  local log="$1" line n m total=0 tenth last=-1 width=80 fd
  exec {fd}>>"$log"
  if [ -t 2 ]; then
    width=$(tput cols 2>/dev/null || echo 80)
  fi
  while IFS= read -r line; do
    printf '%s\n' "$line" >&"$fd"
    [[ "$line" =~ ^\[([0-9]+)/([0-9]+)\]\ (.*)$ ]] || continue
    n=${BASH_REMATCH[1]}
    m=${BASH_REMATCH[2]}
    [ "$n" -gt 0 ] || continue
    if [ -t 2 ]; then
      line=$(printf '  [%d/%d] %s' "$n" "$m" "${BASH_REMATCH[3]}")
      printf '\r\033[K%s' "${line:0:$((width - 1))}" >&2
    else
      if [ "$m" -ne "$total" ]; then
        total=$m  # ninja restarted (cmake re-ran): count again
        last=-1
      fi
      tenth=$((n * 10 / m))
      if [ "$tenth" -gt "$last" ]; then
        last=$tenth
        printf '  [%d/%d] %d %%\n' "$n" "$m" $((n * 100 / m)) >&2
      fi
    fi
  done
  if [ -t 2 ]; then printf '\r\033[K' >&2; fi
  exec {fd}>&-
}

# heli_build_failed LOG WHAT: the first error in LOG and its last lines, then exit 1.
heli_build_failed() {
  local log="$1" what="$2" first
  echo "$what failed. The whole output: $log" >&2
  if [ "$(wc -l <"$log")" -le 40 ]; then
    cat "$log" >&2
    exit 1
  fi
  first=$(grep -n -m1 -iE '(^|[^a-z_])error([: ]|$)' "$log" | cut -d: -f1 || true)
  if [ -z "$first" ]; then
    first=$(grep -n -m1 'FAILED:' "$log" | cut -d: -f1 || true)
  fi
  if [ -n "$first" ]; then
    echo "--- the first error (line $first of $log) ---" >&2
    sed -n "${first},$((first + 14))p" "$log" >&2
  fi
  echo "--- the last 20 lines of $log ---" >&2
  tail -n 20 "$log" >&2
  exit 1
}

# heli_build BUILD_DIR TARGET [cmake args...]: configures BUILD_DIR with the args if it is not
# yet; an existing folder keeps its settings, except that a -DCMAKE_BUILD_TYPE= among the args
# that differs from its own is applied. Then builds TARGET (all: everything). Quiet: everything
# cmake, ninja, the compiler and fastddsgen print goes to BUILD_DIR/build.log (or
# $HELI_BUILD_LOG).
heli_build() {
  local dir="$1" target="$2"
  shift 2
  mkdir -p "$dir"
  local log="${HELI_BUILD_LOG:-$dir/build.log}"
  : >"$log"
  local cache="$dir/CMakeCache.txt" reconfigure=0 arg want have
  if [ -f "$cache" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$cache"; then
    echo "$dir was configured with another CMake generator than Ninja: remove it, or give" \
      "another folder (HELI_BUILD_DIR)" >&2
    exit 1
  fi
  if [ ! -f "$cache" ] || [ ! -f "$dir/build.ninja" ]; then
    reconfigure=1
  else
    for arg in "$@"; do
      case "$arg" in
        -DCMAKE_BUILD_TYPE=*)
          want="${arg#-DCMAKE_BUILD_TYPE=}"
          have="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$cache")"
          [ "$want" = "$have" ] || reconfigure=1
          ;;
      esac
    done
  fi
  if [ "$reconfigure" -eq 1 ]; then
    heli_log "configuring $dir"
    if ! cmake -S "$HELI_ROOT" -B "$dir" -G Ninja "$@" >>"$log" 2>&1; then
      heli_build_failed "$log" "configuring $dir"
    fi
  fi
  heli_log "building $target in $dir (output in $log)"
  local rc=0
  {
    cmake --build "$dir" --target "$target" -j "$(nproc)" 2>&1 | heli_progress "$log"
    rc=${PIPESTATUS[0]}
  } || true
  if [ "$rc" -ne 0 ]; then
    heli_build_failed "$log" "building $target"
  fi
}

# heli_node_modules: the npm packages the tests' JavaScript clients use, at the exact versions of
# tests/integration/mcap/package-lock.json, into build/node/ (npm ci, no install scripts; again
# only when the lock file changed). Its output goes to build/node/npm.log. Without the registry
# it warns and goes on: the tests that need the packages then fail by name, the others run.
heli_node_modules() {
  local src="$HELI_ROOT/tests/integration/mcap" dest="$HELI_ROOT/build/node"
  if [ -f "$dest/installed.lock" ] && cmp -s "$src/package-lock.json" "$dest/installed.lock"; then
    return 0
  fi
  if ! command -v npm >/dev/null 2>&1; then
    local saved=("${HELI_PACKAGES[@]}")
    HELI_PACKAGES=(npm) # Debian's, beside Debian's nodejs
    heli_ensure_packages
    HELI_PACKAGES=("${saved[@]}")
  fi
  mkdir -p "$dest"
  rm -f "$dest/installed.lock"
  cp "$src/package.json" "$src/package-lock.json" "$dest/"
  heli_log "installing the tests' npm packages into $dest (npm ci)"
  if (cd "$dest" && npm ci --no-audit --no-fund --ignore-scripts) >"$dest/npm.log" 2>&1; then
    cp "$src/package-lock.json" "$dest/installed.lock"
  else
    tail -n 20 "$dest/npm.log" >&2
    heli_log "WARNING: npm ci failed in $dest (whole output: $dest/npm.log); the tests that" \
      "read recordings with npm packages will fail"
  fi
}
