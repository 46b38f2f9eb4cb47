#!/usr/bin/env bash
# Installs the Debian 12 packages dssi builds against. Idempotent: does nothing when all are present.
#   tools/install-deps.sh           build and test dependencies
#   tools/install-deps.sh --plots   also Debian's matplotlib, for tools/plot_*.py
set -euo pipefail
pkgs=(g++ cmake make python3 libomp-dev libeigen3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev doctest-dev)
[ "${1:-}" = "--plots" ] && pkgs+=(python3-matplotlib)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends -o DPkg::Lock::Timeout=600 "${missing[@]}"
