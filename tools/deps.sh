#!/bin/sh
# tools/deps.sh PKG... : make sure the Debian packages mgc needs are installed.
# As root: apt-get update (once) and install the missing ones.  Otherwise print
# the exact apt-get line and fail.
missing=""
for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ]; then
    echo "mgc: installing Debian packages:$missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y --no-install-recommends $missing || exit 1
else
    echo "mgc: missing Debian packages; run:" >&2
    echo "  sudo apt-get install -y --no-install-recommends$missing" >&2
    exit 1
fi
