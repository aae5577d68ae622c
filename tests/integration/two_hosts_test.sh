#!/usr/bin/env bash
# gazed on one host, gazectl on another: two network namespaces joined by a veth pair
# stand in for two machines. gazed streams frames to the other host over UDP (unicast
# discovery through dds.peers), and the bytes counted on the link prove they crossed it.
# gazeview on the second host then shows the first host's gazed: its page's WebSocket
# carries the left eye, and its calls reach gazed's gRPC across the link.
# Needs root (ip netns). Usage: two_hosts_test.sh GAZED GAZECTL GAZEVIEW
set -euo pipefail
gazed=$1 gazectl=$2 gazeview=$3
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
ip netns exec "$a" "$gazed" --dds-domain 40 --grpc-address 10.77.0.1:50051 --set dds.interface=10.77.0.1 \
  --set dds.peers=10.77.0.2 >/dev/null 2>&1 &
out=$(ip netns exec "$b" "$gazectl" --domain 40 --timeout 20 --dds-interface 10.77.0.2 \
  --dds-peers 10.77.0.1 watch frames --count 60)
echo "$out"
sent=$(( $(tx_bytes) - before ))
echo "bytes sent over the link: $sent"
grep -Eq "^total: 60 frames, .*dropped 0(,|$)" <<<"$out"
# 60 frames of 320x240 rgb8 are 13.8 MB: they must have crossed the link, not shared memory.
[ "$sent" -gt $((60 * 320 * 240 * 3)) ]

ip netns exec "$b" "$gazeview" --address 10.77.0.1:50051 --domain 40 --dds-interface 10.77.0.2 \
  --dds-peers 10.77.0.1 --listen 127.0.0.1:8080 >/dev/null 2>&1 &
ip netns exec "$b" /usr/bin/python3 - <<'PY'
import json, struct, time, urllib.request
import websocket
for _ in range(100):  # gazeview starting
    try:
        socket = websocket.create_connection("ws://127.0.0.1:8080/live", timeout=20)
        break
    except OSError:
        time.sleep(0.1)
deadline = time.monotonic() + 20
while True:
    message = socket.recv()
    if isinstance(message, bytes):
        header = json.loads(message[4:4 + struct.unpack(">I", message[:4])[0]])
        if header["channel"] == "left_eye":
            break
    assert time.monotonic() < deadline, "no left-eye frame through gazeview within 20 s"
print(f"gazeview on the other host: left eye frame {header['sequence']}, {header['width']}x{header['height']}")
reply = json.load(urllib.request.urlopen(urllib.request.Request(
    "http://127.0.0.1:8080/api/call/GetStatus", data=b"{}", method="POST"), timeout=20))
assert reply["ok"], reply
print(f"gazeview on the other host: GetStatus says gazed {reply['reply']['version']}, DDS domain {reply['reply']['dds_domain']}")
PY
echo "two_hosts_test: ok"
