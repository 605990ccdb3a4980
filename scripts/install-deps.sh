#!/usr/bin/env bash
# Installs every Debian package solvo needs; a no-op when all are present.
# Safe to run again. Needs root (or sudo) only when something is missing.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)

packages=(
  # build tools
  build-essential cmake ninja-build ccache pkg-config clang-format git
  # libraries
  libeigen3-dev libcgal-dev libassimp-dev libhdf5-dev libyaml-cpp-dev nlohmann-json3-dev
  libvtk9-dev catch2 libcli11-dev libspdlog-dev libfmt-dev libbenchmark-dev
  # counter-based random streams, the same on host and device (bubbles)
  librandom123-dev
  # terrain (heightfield shapes): 16-bit PNG, NumPy .npy (xtensor), fractal noise
  libpng-dev libxtensor-dev libnoise-dev
  # batch studies on a real scheduler (solvo sweep --launcher slurm, its CTest)
  slurm-wlm munge
  # test shapes (Stanford bunny in its data) and Python users' tools
  libcgal-demo python3 python3-numpy python3-h5py python3-matplotlib
  # pip install ./python (docs/analysis.md), offline: pip, venv and setuptools
  python3-pip python3-venv python3-setuptools
  # an X server without a screen, for ParaView renders of the docs figures
  xvfb xauth
  # ParaView (pvpython); python3-paraview is unpacked privately, see below
  paraview
  # the fuzz preset (tests/fuzz, docs/reliability.md): clang with libFuzzer, ASan, UBSan, OpenMP
  clang-16 libfuzzer-16-dev libclang-rt-16-dev libomp-16-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

sudo_cmd=()
if [ "$(id -u)" != 0 ]; then sudo_cmd=(sudo); fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# python3-paraview conflicts with python3-vtk9 (which libvtk9-dev requires), so it is
# unpacked into an ignored folder rather than installed; tools/pvpython launches it.
pv_dir="$root/tools/paraview"
if [ ! -d "$pv_dir/usr/lib/python3/dist-packages/paraview" ]; then
  echo "install-deps: unpacking python3-paraview into tools/paraview"
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get download python3-paraview >/dev/null 2>&1 ||
    { "${sudo_cmd[@]}" apt-get update -qq && apt-get download python3-paraview; })
  mkdir -p "$pv_dir"
  dpkg-deb -x "$tmp"/python3-paraview_*.deb "$pv_dir"
  rm -rf "$tmp"
fi
echo "install-deps: all dependencies present"
