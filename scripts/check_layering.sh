#!/usr/bin/env bash
# Reads every #include "..." in the repository and fails on an arrow against the layering
# (DESIGN.md, "Layout"), written down once, here:
#   - common/ (units, options checks) includes nothing of ours; every folder may include it;
#   - the libraries (robot_sim, tracking, segmentation, recognition, headpose) include
#     only themselves: never service/, clients/, each other, gRPC or DDS;
#   - inside service/, each folder includes only itself and the folders before it:
#       base < camera < dds < robot < stages < behaviour < grpc < app
#   - clients/ include service/base and service/dds only (never the daemon);
#   - tests/ may include anything.
# Usage: scripts/check_layering.sh [REPO_ROOT]. Prints each wrong arrow; exit 1 if any.
set -euo pipefail
root=${1:-$(dirname "$0")/..}
cd "$root"
service_order=(base camera dds robot stages behaviour grpc app)
libraries=(robot_sim tracking segmentation recognition headpose)
declare -A rank
for i in "${!service_order[@]}"; do rank[${service_order[$i]}]=$i; done
middleware='^(gaze/v1/|[a-z_]+_msgs/|grpc|grpcpp/|fastdds/|fastrtps/|google/protobuf/)'
bad=0
complain() { echo "$1: includes \"$2\": $3"; bad=1; }
while IFS= read -r file; do
  top=${file%%/*}
  while IFS= read -r included; do
    case $top in
      service)
        if [[ $included == service/* ]]; then
          from_folder=${file#service/}; from_folder=${from_folder%%/*}
          to_folder=${included#service/}; to_folder=${to_folder%%/*}
          from=${rank[$from_folder]:--1} to=${rank[$to_folder]:-99}
          ((to <= from)) || complain "$file" "$included" "service/$from_folder comes before service/$to_folder (${service_order[*]})"
        elif [[ $included == clients/* || $included == tests/* ]]; then
          complain "$file" "$included" "the service never includes clients or tests"
        fi ;;
      clients)
        if [[ $included == service/* && $included != service/base/* && $included != service/dds/* ]]; then
          complain "$file" "$included" "clients use service/base and service/dds only, never the daemon"
        fi ;;
      tests) ;;
      common)
        [[ $included == common/* ]] || complain "$file" "$included" "common/ includes nothing but itself" ;;
      *)
        if [[ " ${libraries[*]} " == *" $top "* ]]; then
          other=${included%%/*}
          if [[ $other == common ]]; then
            :
          elif [[ $other == service || $other == clients || $other == tests ]]; then
            complain "$file" "$included" "a library never includes $other"
          elif [[ $included =~ $middleware ]]; then
            complain "$file" "$included" "a library knows nothing of gRPC or DDS"
          elif [[ " ${libraries[*]} " == *" $other "* && $other != "$top" ]]; then
            complain "$file" "$included" "the libraries do not include each other"
          fi
        fi ;;
    esac
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
done < <(git ls-files '*.h' '*.cc' '*.h.in')
if ((bad)); then
  echo "check_layering: arrows against the layering above" >&2
  exit 1
fi
echo "check_layering: every include keeps to the layering"
