#!/usr/bin/env bash
# Installs every Debian package corvid needs to build, test and benchmark.
# Usage: sudo scripts/install-deps.sh   (or as root). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev coinor-libipopt-dev libfcl-dev libccd-dev
  liburdfdom-dev liburdfdom-tools
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  python3 python3-yaml python3-matplotlib
  nodejs chromium ompl-demos
  slurmctld slurmd slurm-client munge
)
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${packages[@]}"
# Debian's nodejs ships npm separately; other node builds bring their own.
command -v npm >/dev/null 2>&1 || apt-get install -y -qq --no-install-recommends npm

# npm packages (three.js and esbuild for the viewer, the `strips` planner) come from the npm
# registry at the versions of the committed lock files. Fetch them into npm's cache now, so
# that the build's `npm ci --prefer-offline` steps install them without the network.
here=$(cd "$(dirname "$0")/.." && pwd)
for lock in "$here/src/viewer/package-lock.json" "$here/scripts/strips-planner/package-lock.json"; do
  [ -f "$lock" ] || continue
  tmp=$(mktemp -d)
  cp "$(dirname "$lock")/package.json" "$lock" "$tmp/"
  (cd "$tmp" && npm ci --no-audit --no-fund --loglevel=error --ignore-scripts >/dev/null)
  rm -rf "$tmp"
done
