# A private ROS session for the scripts that run the system (record_bag, explore):
# its own roscore on a free port, background processes tracked by PID and stopped in
# reverse order on exit or Ctrl-C. Sourced after common.sh; the caller sets
# session_name (for messages) and may define session_on_failure (runs when the script
# fails, before the processes stop) and session_on_exit (runs after they stopped). With ROAM_KEEP_LOGS=DIR in the environment the
# session's logs (the spawned processes' output, ROS logs) are copied to DIR at the end.
#
#   session_start              temp dir $session_tmp, roscore, ROS_MASTER_URI exported
#   session_open               only the temp dir and the clean-up (the caller starts masters)
#   session_spawn NAME SIG CMD...  runs CMD in the background, log $session_tmp/NAME.log;
#                              SIG (INT or TERM) is what stops it; its PID in $spawned_pid
#   session_stop PID           stops one spawned process now
#   session_wait_until S CMD...  waits up to S seconds for CMD to succeed, failing early
#                              when a spawned process died

session_pids=() session_signals=() session_names=() session_ok=false

# session_kill PID SIGNAL NAME: the signal, up to 15 s to end, then SIGKILL.
session_kill() {
  local pid=$1 signal=$2 name=$3
  kill -0 "$pid" 2>/dev/null || return 0
  kill "-$signal" "$pid" 2>/dev/null || true
  for _ in $(seq 150); do kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null || true; return 0; }; sleep 0.1; done
  echo "$session_name: $name (pid $pid) did not stop on SIG$signal; killing it" >&2
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}

session_cleanup() {
  trap - EXIT INT TERM
  if ! $session_ok; then
    declare -F session_on_failure >/dev/null && session_on_failure
    for f in "$session_tmp"/*.log; do [ -f "$f" ] && { echo "--- $f (last lines):" >&2; tail -n 20 "$f" >&2; }; done
  fi
  local i
  for ((i = ${#session_pids[@]} - 1; i >= 0; i--)); do
    [ -n "${session_pids[i]}" ] && session_kill "${session_pids[i]}" "${session_signals[i]}" "${session_names[i]}"
  done
  declare -F session_on_exit >/dev/null && session_on_exit
  if [ -n "${ROAM_KEEP_LOGS:-}" ]; then
    mkdir -p "$ROAM_KEEP_LOGS" && cp -r "$session_tmp"/. "$ROAM_KEEP_LOGS"/ && echo "== logs kept in $ROAM_KEEP_LOGS"
  fi
  rm -rf "$session_tmp"
}

session_spawn() {
  local name=$1 signal=$2; shift 2
  "$@" >"$session_tmp/$name.log" 2>&1 &
  spawned_pid=$!
  session_pids+=("$spawned_pid") session_signals+=("$signal") session_names+=("$name")
}

session_stop() {
  local i
  for i in "${!session_pids[@]}"; do
    if [ "${session_pids[i]}" = "$1" ]; then
      session_kill "$1" "${session_signals[i]}" "${session_names[i]}"
      session_pids[i]=""
    fi
  done
}

session_wait_until() {
  local seconds=$1; shift
  local end=$((SECONDS + seconds)) pid
  until "$@" >/dev/null 2>&1; do
    for pid in "${session_pids[@]}"; do
      [ -z "$pid" ] || kill -0 "$pid" 2>/dev/null || die "a started process (pid $pid) ended early"
    done
    [ $SECONDS -lt $end ] || return 1
    sleep 0.2
  done
}

session_open() {
  set +u  # catkin's setup.bash reads unset variables
  source "$ws/devel/setup.bash"
  set -u
  session_tmp=$(mktemp -d "/tmp/roam_${session_name}.XXXXXX")
  trap session_cleanup EXIT
  trap 'exit 130' INT TERM
}

# free_port: a TCP port nobody listens on now.
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

session_start() {
  session_open
  local port
  port=$(free_port)
  export ROS_MASTER_URI=http://localhost:$port ROS_HOSTNAME=localhost ROS_LOG_DIR=$session_tmp/ros
  step "roscore on port $port"
  session_spawn roscore TERM roscore -p "$port"
  session_wait_until 30 rosparam get /run_id || die "roscore did not come up within 30 s"
}

# has_subscriber TOPIC [NODE]: TOPIC has a subscriber (the node named NODE).
has_subscriber() { rostopic info "$1" | sed -n '/^Subscribers:/,$p' | grep -q "^ \* ${2:-}"; }
