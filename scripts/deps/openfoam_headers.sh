#!/usr/bin/env bash
# The OpenFOAM v1912 header tree (src/ with lnInclude dirs, and wmake/) from the Debian
# source package: Debian ships the libraries but no headers.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"

if [ -f "$OPENFOAM_SRC_TREE/.complete" ]; then
    echo "OpenFOAM headers up to date: $OPENFOAM_SRC_TREE"
    exit 0
fi
if ! build_lock openfoam_headers "$OPENFOAM_SRC_TREE/.complete"; then
    echo "OpenFOAM headers up to date: $OPENFOAM_SRC_TREE (built while waiting for the lock)"
    exit 0
fi

tarball=$("$SHOTCRETE_ROOT/scripts/deps/fetch_source.sh" openfoam "openfoam_${OPENFOAM_DEB_VERSION}.orig.tar.bz2")
work="$OPENFOAM_SRC_TREE.tmp.$$"
rm -rf "$work"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
tar --no-same-owner -xjf "$tarball" -C "$work" --strip-components=1 --wildcards '*/src/*' '*/wmake/*'
# Flat lnInclude dirs: the raw src dirs are not usable as include paths.
find "$work/src" -name Make -type d | while read -r make_dir; do
    "$work/wmake/wmakeLnInclude" -u "$(dirname "$make_dir")" >/dev/null 2>&1
done
touch "$work/.complete"
rm -rf "$OPENFOAM_SRC_TREE"
mv "$work" "$OPENFOAM_SRC_TREE"
trap - EXIT
prune_cache_dir "$SHOTCRETE_CACHE/openfoam" 2
echo "OpenFOAM headers ready: $OPENFOAM_SRC_TREE"
