#!/usr/bin/env bash
# Installs the Debian 12 packages the package, its tests and its documentation need.
# Runs apt-get only when a package is missing, so repeated runs are quick.
set -euo pipefail
packages=(g++ cmake make libcgal-dev libeigen3-dev libboost-dev libboost-graph-dev
          libboost-test-dev libsuitesparse-dev doxygen ccache clang-14 libclang-rt-14-dev
          # issue 14: the external checks of the written files (gmsh -check, meshio) and the
          # Python module fqm (pybind11, built against Debian's /usr/bin/python3) with its tests;
          # about 40 s to install on the CI machine (41 packages with their dependencies)
          gmsh python3-meshio python3-dev pybind11-dev python3-numpy python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
