#!/usr/bin/env bash
# scripts/check_layering.sh must fail, naming the file and the rule, on each kind of wrong
# arrow: a service folder including a later one, a client including the daemon, a library
# including middleware, common/ including anything of ours. Usage: wrong_arrows_fail.sh REPO_ROOT
set -euo pipefail
root=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/service/dds" "$work/service/stages" "$work/clients" "$work/tracking" "$work/common"
echo '#include "service/app/config.h"' > "$work/service/dds/topics.h"
echo '#include "service/stages/gaze_stage.h"' > "$work/clients/gazectl_main.cc"
echo '#include "fastdds/dds/topic/Topic.hpp"' > "$work/tracking/attention.h"
echo '#include "tracking/egomap.h"' > "$work/common/units.h"
echo '#include "service/base/log.h"' > "$work/service/stages/ok.h"
echo '#include "common/units.h"' > "$work/tracking/ok.h"
git -C "$work" init -q && git -C "$work" add -A
if out=$("$root/scripts/check_layering.sh" "$work" 2>&1); then
  echo "FAIL: check_layering passed a tree with wrong arrows:"; echo "$out"; exit 1
fi
for expected in \
  'service/dds/topics.h: includes "service/app/config.h": service/dds comes before service/app' \
  'clients/gazectl_main.cc: includes "service/stages/gaze_stage.h": clients use service/base and service/dds only' \
  'tracking/attention.h: includes "fastdds/dds/topic/Topic.hpp": a library knows nothing of gRPC or DDS' \
  'common/units.h: includes "tracking/egomap.h": common/ includes nothing but itself'; do
  grep -qF "$expected" <<<"$out" || { echo "FAIL: expected '$expected' in:"; echo "$out"; exit 1; }
done
if grep -q "ok.h" <<<"$out"; then echo "FAIL: a right arrow was reported:"; echo "$out"; exit 1; fi
echo "check_layering names every wrong arrow and only those"
