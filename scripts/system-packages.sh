#!/usr/bin/env bash
# Install the Debian packages that are missing: system-packages.sh PACKAGE:COMMAND ...
# A package counts as present when its command is on PATH; nothing is run (no apt-get update)
# when every one is. As root, or with sudo that needs no password, the missing ones are
# installed; otherwise this stops at once and prints the one command to run.
set -euo pipefail
missing=()
for pair in "$@"; do
  command -v "${pair#*:}" >/dev/null 2>&1 || missing+=("${pair%%:*}")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if ! command -v apt-get >/dev/null 2>&1; then
  echo "Missing: ${missing[*]}. This is not a Debian-like system: install them with its" \
    "package manager, then run make again." >&2
  exit 1
fi
if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  as_root=(sudo -n)
else
  echo "Missing Debian packages: ${missing[*]}. Install them with" >&2
  echo "    sudo apt-get install ${missing[*]}" >&2
  echo "then run make again." >&2
  exit 1
fi
echo "Installing the missing Debian packages: ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
