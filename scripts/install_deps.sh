#!/usr/bin/env bash
# Installs every build and test dependency from Debian's packages (Debian 12).
# Usage: bash scripts/install_deps.sh      (uses sudo when not root)
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libqhull-dev libfcl-dev libccd-dev libassimp-dev
  libembree-dev libyaml-cpp-dev libsqlite3-dev liburdfdom-dev libhdf5-dev libmujoco-dev
  catch2 libbenchmark-dev nlohmann-json3-dev libcli11-dev
  clang libclang-rt-14-dev libomp-14-dev
  chromium chromium-driver python3 mkdocs libjs-three
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-h5py
  slurm-wlm munge
  python3-venv python3-setuptools python3-wheel
)
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
