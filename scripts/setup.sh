#!/usr/bin/env bash
# Installs exactly the Debian 12 packages gin-cpp needs. Idempotent: when everything is present
# it does not touch apt. Needs root only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libtorch-dev            # LibTorch 1.13 (CPU)
  libopenblas0-pthread    # the BLAS libtorch calls: ~16x faster matmuls than reference BLAS (README)
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libcli11-dev
  libgtest-dev googletest libbenchmark-dev
  libboost-dev            # Boost.Geometry: independent oracle in the geometry property tests
  libcairo2-dev           # PNG/SVG drawing for plots and renders
  libgif-dev              # animated GIF of gin render
  sumo sumo-tools         # SUMO 1.15: libsumocpp, netgenerate, duarouter
  python3-torch           # checks that exported TorchScript loads in Python
  xvfb xauth              # xvfb-run: the --gui test runs sumo-gui on a virtual display
  slurm-wlm munge         # gin sweep --slurm; the slow tests start a local slurmctld + slurmd
  openmpi-bin             # mpirun: gin sweep ranks (docs/SCALING.md)
)

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: these packages are missing: ${missing[*]}" >&2
    echo "setup.sh: run as root (sudo scripts/setup.sh) to install them with apt-get" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#PACKAGES[@]} packages present"
fi

# Debian's libtorch calls libblas.so.3 through update-alternatives: make sure it is OpenBLAS.
blas_link=libblas.so.3-x86_64-linux-gnu
openblas=/usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3
current=$(update-alternatives --query "$blas_link" 2>/dev/null | sed -n 's/^Value: //p')
if [ "$current" != "$openblas" ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: libblas.so.3 points to '$current', not OpenBLAS; run as root to switch" >&2
    exit 1
  fi
  update-alternatives --set "$blas_link" "$openblas"
fi
echo "setup.sh: BLAS is $openblas"
