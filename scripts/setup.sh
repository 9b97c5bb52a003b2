#!/usr/bin/env bash
# Installs every Debian package FlyAware needs, and the npm package of the MAVLink test peer
# (node-mavlink, pinned by test/mavlink/package-lock.json, into test/mavlink/node_modules).
# Idempotent: it asks dpkg what is missing, and runs `apt-get update` and `apt-get install` only
# when something is; npm runs only when the peer is not installed at the locked version.
set -eo pipefail

PACKAGES=(
  # toolchain and test/benchmark frameworks
  build-essential cmake pkg-config libgtest-dev libgmock-dev libbenchmark-dev clang-format
  # fuzzing (make fuzz): Debian's clang with its libFuzzer and sanitizer runtimes
  clang-14 libclang-rt-14-dev libfuzzer-14-dev
  # ROS 1 (Debian's packages; ROS lives in /usr)
  catkin ros-core-dev ros-base-dev ros-message-generation ros-message-runtime
  librostest-dev python3-rostest python3-roslaunch python3-rosnode rosbash python3-nose
  libtf2-ros-dev libtf2-eigen-dev libtf2-geometry-msgs-dev libsensor-msgs-dev
  libgeometry-msgs-dev libvisualization-msgs-dev libstd-srvs-dev libnav-msgs-dev
  libmessage-filters-dev libnodeletlib-dev libnodeletlib-tools libnodelet-dev pluginlib-dev
  liburdf-dev
  ros-robot-state-publisher tf2-tools python3-geometry-msgs python3-sensor-msgs
  python3-visualization-msgs python3-tf2-msgs python3-std-srvs python3-nav-msgs
  rviz python3-rviz librosbag-dev python3-rosbag topic-tools
  # core libraries
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcurl4-openssl-dev
  # perception
  libpcl-dev libpcl-conversions-dev libopencv-dev libcv-bridge-dev libimage-transport-dev
  # simulator and headless rendering
  libmujoco-dev libegl-dev libegl-mesa0 libosmesa6-dev libgl1-mesa-dri
  # evaluation, plots and screenshots; experiment sweeps (--jobs)
  python3-numpy python3-matplotlib python3-yaml xvfb xauth imagemagick parallel
  # the independent MAVLink peer of test/mavlink (node and npm)
  nodejs
)

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
peer() {
  local dir="$here/test/mavlink"
  if [[ -f "$dir/node_modules/.package-lock.json" ]] && cmp -s <(sed -n '/"node_modules\/node-mavlink"/,/}/p' "$dir/package-lock.json") \
      <(sed -n '/"node_modules\/node-mavlink"/,/}/p' "$dir/node_modules/.package-lock.json"); then
    echo "setup: node-mavlink present"
    return
  fi
  echo "setup: installing node-mavlink into test/mavlink (npm ci)"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
}

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  peer
  exit 0
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
[[ "$(id -u)" -eq 0 ]] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
peer
