# Shared shell helpers: project paths, cache keys and timed steps.
# Sourced by the scripts in scripts/; not executable on its own.
# SPDX-License-Identifier: GPL-3.0-or-later

# Repository root, whatever the caller's working directory.
SHOTCRETE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
export SHOTCRETE_ROOT

# Everything built or downloaded lives here, outside the repository.
SHOTCRETE_CACHE="${SHOTCRETE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/shotcrete-cfd-dem}"
export SHOTCRETE_CACHE

OPENFOAM_VERSION=1912
OPENFOAM_DEB_VERSION=1912.200626
LIGGGHTS_VERSION=3.8.0
LIGGGHTS_DEB_VERSION=3.8.0+repack1

# Short content hash of files and directories (paths relative to the repo root).
# Any change to a listed file, or a file added under a listed directory, changes the key.
content_key() {
    local path
    (
        cd "$SHOTCRETE_ROOT"
        for path in "$@"; do
            if [ -d "$path" ]; then
                find "$path" -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum
            else
                sha256sum "$path"
            fi
        done
    ) | sha256sum | cut -c1-12
}

openfoam_headers_key() {
    echo "v${OPENFOAM_DEB_VERSION}-$(content_key scripts/deps/openfoam_headers.sh)"
}

liggghts_key() {
    echo "${LIGGGHTS_DEB_VERSION}-$(content_key scripts/deps/liggghts.sh coupling/liggghts)"
}

venv_key() {
    echo "py$(python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')-$(content_key requirements.lock)"
}

solver_key() {
    echo "$(liggghts_key)-$(content_key scripts/build_solver.sh coupling/Make.options coupling/src coupling/cfdDemFoam)"
}

OPENFOAM_SRC_TREE="$SHOTCRETE_CACHE/openfoam/$(openfoam_headers_key)"
LIGGGHTS_PREFIX="$SHOTCRETE_CACHE/liggghts/$(liggghts_key)"
SHOTCRETE_VENV="$SHOTCRETE_CACHE/venv/$(venv_key)"
SOLVER_PREFIX="$SHOTCRETE_CACHE/solver/$(solver_key)"
export OPENFOAM_SRC_TREE LIGGGHTS_PREFIX SHOTCRETE_VENV SOLVER_PREFIX

# Run a named step, print its duration. Usage: step "name" command args...
step() {
    local name="$1"
    shift
    local t0 ms
    t0=$(date +%s%N)
    printf '==> %s\n' "$name"
    "$@"
    ms=$((($(date +%s%N) - t0) / 1000000))
    printf '<== %s: %d.%01d s\n' "$name" "$((ms / 1000))" "$((ms % 1000 / 100))"
}

# Serialise the builders of one cache part: checkouts sharing the cache (worktrees) may
# run make deps at once. Usage: build_lock NAME MARKER; returns 1 when MARKER appeared
# (another builder finished the part) while waiting for the lock.
build_lock() {
    mkdir -p "$SHOTCRETE_CACHE/build"
    exec 9>"$SHOTCRETE_CACHE/build/$1.lock"
    flock 9
    [ ! -f "$2" ]
}

die() {
    printf 'error: %s\n' "$*" >&2
    exit 1
}

# Keep the newest N entries of a cache directory (old keys pile up otherwise), and any
# entry made in the last two days: several checkouts (git worktrees) may share one cache,
# each needing its own key, and must not delete each other's builds.
prune_cache_dir() {
    local dir="$1" keep="$2"
    [ -d "$dir" ] || return 0
    # shellcheck disable=SC2012
    ls -1t "$dir" | tail -n +"$((keep + 1))" | while read -r old; do
        [ -n "$(find "${dir:?}/$old" -maxdepth 0 -mmin +2880)" ] || continue
        rm -rf "${dir:?}/$old"
    done
}
