#!/usr/bin/env bash
# Installs the Debian 12 packages DockSight builds, tests and runs with.
# Idempotent: packages already present are skipped, and the package lists are refreshed only
# when something is missing, so a second run costs a second.
set -euo pipefail

packages=(
  # toolchain
  cmake ninja-build g++ pkg-config ccache git
  # core
  qt6-base-dev libopencv-dev libeigen3-dev
  # console
  libqt6opengl6-dev qt6-charts-dev qt6-qpa-plugins libvtk9-dev libgl-dev
  # cameras
  libaravis-dev libusb-1.0-0-dev aravis-tools
  # tests and benchmarks
  libbenchmark-dev xvfb xauth x11-apps libgl1-mesa-dri
  # fuzzing (libFuzzer comes with clang's runtime libraries)
  clang-14 libclang-rt-14-dev
  # the Slurm study test: a one-node cluster on 127.0.0.1 (scripts/slurm/start-local-slurm.sh);
  # about 10 MB; the tests start their own daemons from a private config, never the packages' services
  munge slurmctld slurmd slurm-client
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
