# Shared by scripts/setup and scripts/test (sourced, not run).

# ROS 1 on Debian lives in /usr; another python3 first in PATH (pyenv, conda) lacks
# catkin_pkg and breaks the build.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
ws=$repo/.ws          # catkin workspace, git-ignored; .ws/src/roam -> $repo
log_dir=$ws/log
jobs=${ROAM_JOBS:-2}

die() { echo "$(basename "$0"): ERROR: $*" >&2; exit 1; }
step() { echo "== $*"; }

# roam_catkin_make LOG [TARGET...] [-jN]: catkin_make in the workspace with full
# (VERBOSE) output in LOG, printed when it fails. The CMake arguments are the same
# on every call, so catkin_make re-runs CMake only when an input changed.
roam_catkin_make() {
  local log=$1; shift
  mkdir -p "$(dirname "$log")"
  step "catkin_make $* (full output: $log)"
  if ! (cd "$ws" && catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
          "$@" VERBOSE=1) >"$log" 2>&1; then
    cat "$log" >&2
    die "catkin_make $* failed in $ws; full output above and in $log"
  fi
}

# ensure_packages PACKAGE...: installs the Debian packages that are missing (apt-get, as
# root or through sudo) and dies naming those that could not be installed.
installed() { [ "$(dpkg-query -W -f='${db:Status-Abbrev}' "$1" 2>/dev/null)" = "ii " ]; }
ensure_packages() {
  local p missing=() still=()
  for p in "$@"; do installed "$p" || missing+=("$p"); done
  if [ ${#missing[@]} -eq 0 ]; then
    step "Debian packages: all $# installed"
    return 0
  fi
  step "installing Debian packages: ${missing[*]}"
  # env after sudo: sudo drops the caller's environment, DEBIAN_FRONTEND included.
  local apt=(env DEBIAN_FRONTEND=noninteractive apt-get)
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 \
      || die "missing Debian packages (${missing[*]}); not root and no sudo to install them"
    apt=(sudo "${apt[@]}")
  fi
  "${apt[@]}" update || die "apt-get update failed"
  "${apt[@]}" install -y --no-install-recommends "${missing[@]}" \
    || die "apt-get install failed for: ${missing[*]}"
  # apt-get can succeed yet leave a package out (e.g. held); name the ones still missing.
  for p in "${missing[@]}"; do installed "$p" || still+=("$p"); done
  [ ${#still[@]} -eq 0 ] || die "Debian packages could not be installed: ${still[*]}"
}
