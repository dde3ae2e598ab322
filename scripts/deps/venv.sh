#!/usr/bin/env bash
# Python virtual environment with the pinned versions of requirements.lock.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"

if [ -f "$SHOTCRETE_VENV/.complete" ]; then
    echo "Python venv up to date: $SHOTCRETE_VENV"
    exit 0
fi
if ! build_lock venv "$SHOTCRETE_VENV/.complete"; then
    echo "Python venv up to date: $SHOTCRETE_VENV (built while waiting for the lock)"
    exit 0
fi
# venv scripts embed their own path, so the venv is built at its final path;
# it counts as installed only once .complete is written at the end.
rm -rf "$SHOTCRETE_VENV"
python3 -m venv "$SHOTCRETE_VENV"
"$SHOTCRETE_VENV/bin/pip" install -q --disable-pip-version-check --no-input -r "$SHOTCRETE_ROOT/requirements.lock"
touch "$SHOTCRETE_VENV/.complete"
prune_cache_dir "$SHOTCRETE_CACHE/venv" 2
echo "Python venv ready: $SHOTCRETE_VENV"
