# Separate hosts on one machine for a multi-master team (scripts/team --netns): each
# robot in a network namespace of its own with the address 127.77.0.<i> on one private
# bridge, and links between two of them cut and restored by nftables. The addresses
# are loopback ones (route_localnet), so no traffic can leave the machine. Needs root.
# Sourced after common.sh.
#
#   netns_create N       namespaces roam<pid>_1 .. _N, their veths and the bridge
#   netns_address I      robot I's address
#   netns_exec I CMD...  runs CMD in robot I's namespace
#   netns_cut I J        drops every packet between robots I and J (both ways)
#   netns_restore I J    lets them through again
#   netns_kill I         SIGKILL to every process in robot I's namespace (power loss)
#   netns_remove         deletes what netns_create made (also after a partial create)

netns_prefix=roam$$_ netns_bridge=roambr$(( $$ % 100000 )) netns_count=0

netns_address() { echo "127.77.0.$1"; }
netns_name() { echo "${netns_prefix}$1"; }
netns_exec() { local i=$1; shift; ip netns exec "$(netns_name "$i")" "$@"; }

netns_create() {
  [ "$(id -u)" = 0 ] || die "--netns needs root (network namespaces, veths, nftables)"
  command -v nft >/dev/null || die "--netns needs nft (Debian package nftables; scripts/setup installs it)"
  netns_count=$1
  ip link add "$netns_bridge" type bridge || die "cannot create bridge $netns_bridge"
  ip link set "$netns_bridge" up
  local i ns host peer
  for i in $(seq "$netns_count"); do
    ns=$(netns_name "$i") host=${netns_bridge}h$i peer=eth$i
    ip netns add "$ns"
    ip link add "$host" type veth peer name "$peer"
    ip link set "$peer" netns "$ns"
    ip link set "$host" master "$netns_bridge" up
    # 127.0.0.0/8 is the loopback device's as a whole: keep just 127.0.0.1 there, so that
    # 127.77.0.x goes out on the veth, and accept loopback addresses on it.
    netns_exec "$i" sysctl -qw net.ipv4.conf.all.route_localnet=1
    netns_exec "$i" ip link set lo up
    netns_exec "$i" ip route del local 127.0.0.0/8 dev lo table local
    netns_exec "$i" ip addr add "$(netns_address "$i")/24" dev "$peer"
    netns_exec "$i" ip link set "$peer" up
    netns_exec "$i" nft add table inet roam_links
    netns_exec "$i" nft add chain inet roam_links output '{ type filter hook output priority 0; }'
  done
}

# netns_drop I J ACTION: in robot I's namespace, ACTION (add / delete) the rule dropping J.
netns_drop() {
  local i=$1 j=$2 action=$3 handle
  if [ "$action" = add ]; then
    netns_exec "$i" nft add rule inet roam_links output ip daddr "$(netns_address "$j")" drop
  else
    handle=$(netns_exec "$i" nft -a list chain inet roam_links output |
             sed -n "s/.*ip daddr $(netns_address "$j") drop # handle \([0-9]*\)/\1/p")
    [ -n "$handle" ] && netns_exec "$i" nft delete rule inet roam_links output handle "$handle"
  fi
}

netns_cut() { netns_drop "$1" "$2" add && netns_drop "$2" "$1" add; }
netns_restore() { netns_drop "$1" "$2" delete && netns_drop "$2" "$1" delete; }

netns_kill() {
  local pids
  pids=$(ip netns pids "$(netns_name "$1")")
  [ -z "$pids" ] || kill -KILL $pids 2>/dev/null || true
}

netns_remove() {
  local i
  for i in $(seq "$netns_count"); do
    netns_kill "$i"
    ip netns del "$(netns_name "$i")" 2>/dev/null || true
  done
  ip link del "$netns_bridge" 2>/dev/null || true
}
