#!/usr/bin/env bash
# Fresh Debian 12 to a running gazed: installs the packages, builds, and starts the
# service on its embedded default. Arguments go to gazed (e.g. --config FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
exec "${GAZED_BUILD_DIR:-build}/service/gazed" "$@"
