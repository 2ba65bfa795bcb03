# Helpers shared by the namespace rigs (netns-loss-rig.sh, multihost-rig.sh).
# Source it after defining die(); the sourcing script owns CREATED=() (the
# namespaces it made, in creation order) and deletes them in its teardown.

must() { "$@" || die "setup failed: $*"; }

add_ns() {  # add_ns NAME: a namespace with lo up, remembered in CREATED
  must ip netns add "$1"
  CREATED+=("$1")
  must ip -n "$1" link set lo up
}

add_switch() {  # add_switch NAME: a namespace holding bridge br0 (no STP, no multicast snooping)
  add_ns "$1"
  must ip -n "$1" link add br0 type bridge stp_state 0 mcast_snooping 0
  must ip -n "$1" link set br0 up
}
