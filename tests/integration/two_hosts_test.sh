#!/usr/bin/env bash
# gazed on one host, gazectl on another: two network namespaces joined by a veth pair
# stand in for two machines. gazed streams frames to the other host over UDP (unicast
# discovery through dds.peers), and the bytes counted on the link prove they crossed it.
# Needs root (ip netns). Usage: two_hosts_test.sh GAZED GAZECTL
set -euo pipefail
gazed=$1 gazectl=$2
tag=gz$$ a=gz$$a b=gz$$b
cleanup() {
  ip netns pids "$a" 2>/dev/null | xargs -r kill 2>/dev/null || true
  ip netns del "$a" 2>/dev/null || true
  ip netns del "$b" 2>/dev/null || true
}
trap cleanup EXIT
ip netns add "$a"
ip netns add "$b"
ip link add "${tag}x" type veth peer name "${tag}y"
ip link set "${tag}x" netns "$a"
ip link set "${tag}y" netns "$b"
ip -n "$a" addr add 10.77.0.1/24 dev "${tag}x"
ip -n "$b" addr add 10.77.0.2/24 dev "${tag}y"
for ns in "$a" "$b"; do ip -n "$ns" link set lo up; done
ip -n "$a" link set "${tag}x" up
ip -n "$b" link set "${tag}y" up

tx_bytes() { ip -n "$a" -s link show "${tag}x" | awk '/TX:/ {getline; print $1}'; }
before=$(tx_bytes)
ip netns exec "$a" "$gazed" --dds-domain 40 --set dds.interface=10.77.0.1 \
  --set dds.peers=10.77.0.2 >/dev/null 2>&1 &
out=$(ip netns exec "$b" "$gazectl" --domain 40 --timeout 20 --dds-interface 10.77.0.2 \
  --dds-peers 10.77.0.1 watch frames --count 60)
echo "$out"
sent=$(( $(tx_bytes) - before ))
echo "bytes sent over the link: $sent"
grep -q "total: 60 frames" <<<"$out"
grep -q "dropped 0," <<<"$out"
# 60 frames of 320x240 rgb8 are 13.8 MB: they must have crossed the link, not shared memory.
[ "$sent" -gt $((60 * 320 * 240 * 3)) ]
echo "two_hosts_test: ok"
