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
