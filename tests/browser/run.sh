#!/usr/bin/env bash
# The viewer's browser test (CTest: viewer_browser). Usage: run.sh FORAGE_BINARY OUT_DIR
# Installs Debian's chromium (apt-get) and the npm packages (npm ci) when they are missing.
# Exits 77, which CTest reports as skipped, only when chromium cannot be installed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
forage=$(realpath "$1")  # absolute: the script changes directory
out=$(realpath -m "$2")
chromium=${FORAGE_CHROMIUM:-/usr/bin/chromium}  # Debian's; the variable is for testing this script

skip() {
  echo "SKIP: the viewer's browser test needs chromium: $*"
  exit 77
}

# apt-get as root, or through sudo when it needs no password; nothing otherwise.
apt_install() {
  local sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    sudo -n true 2>/dev/null || return 1
    sudo_cmd=(sudo -n)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq && "${sudo_cmd[@]}" apt-get install -y -qq "$@"
}

if [ ! -x "$chromium" ]; then
  echo "run.sh: installing chromium with apt-get"
  apt_install chromium >&2 || skip "it is not installed and apt-get could not install it"
  [ -x "$chromium" ] || skip "apt-get ran but $chromium is still missing"
fi
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "run.sh: installing nodejs and npm with apt-get"
  apt_install nodejs npm >&2 || { echo "run.sh: node and npm are missing and cannot be installed"; exit 1; }
fi
cd "$here"
if [ ! -d node_modules/playwright-core ]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
exec node viewer.test.mjs "$forage" "$out" "$chromium"
