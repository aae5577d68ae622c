#!/usr/bin/env bash
# Installs the Debian 12 packages gazed needs to build, run and test. Idempotent.
set -euo pipefail

# Grouped by what the build finds with them (find_package in CMakeLists.txt).
packages=(
  build-essential cmake pkg-config git
  libopencv-dev opencv-data
  libeigen3-dev
  libceres-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools openjdk-17-jre-headless cpp
  libsimbody-dev
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libgtest-dev libgmock-dev libbenchmark-dev
  libsqlite3-dev
  nlohmann-json3-dev                                           # nlohmann_json: scene files
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri            # OpenGL (EGL): off-screen cameras
  libdlib-dev libdlib-data                                     # dlib + its 68-point face model: landmark baseline
  python-matplotlib-data                                       # grace_hopper.jpg: the simulated person's face, tests
  python3 python3-grpcio python3-protobuf                      # the Python client (clients/python) and its test
  libcivetweb-dev                                              # gazeview's HTTP and WebSocket server
  chromium python3-websocket                                   # gazeview's browser test (DevTools protocol)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
