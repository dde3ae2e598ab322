# Environment of the project: source it (`source scripts/env.sh`) from any directory.
# Puts the project's LIGGGHTS, the coupled solver and the Python venv first on the paths,
# and sets what OpenFOAM needs at run time: an OpenFOAM already in the environment (a
# cluster's `module load openfoam`, which sets WM_PROJECT_DIR) is kept as it is,
# Debian's is used otherwise.
# SPDX-License-Identifier: GPL-3.0-or-later
# shellcheck shell=bash

# shellcheck source=lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh"

if [ -z "${WM_PROJECT_DIR:-}" ] || [ ! -d "$WM_PROJECT_DIR" ]; then
    # Debian's /usr/share/openfoam/etc/bashrc is broken (helper scripts missing); this is
    # enough.
    export WM_PROJECT_DIR=/usr/share/openfoam
    export WM_PROJECT=OpenFOAM
    export WM_PROJECT_VERSION="v${OPENFOAM_VERSION}"
    export FOAM_SRC="$OPENFOAM_SRC_TREE/src"
fi
# The solver is built against these headers, whatever OpenFOAM runs it.
export FOAM_SRC="${FOAM_SRC:-$OPENFOAM_SRC_TREE/src}"
# CI and containers run as root; Open MPI refuses that unless told. Tests run np 2 on
# small machines next to other work: more ranks than cores is allowed in CI and as root
# only (or with SHOTCRETE_OVERSUBSCRIBE=1), never silently for a cluster user.
if [ "$(id -u)" = 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
if [ "$(id -u)" = 0 ] || [ -n "${CI:-}" ] || [ "${SHOTCRETE_OVERSUBSCRIBE:-}" = 1 ]; then
    export OMPI_MCA_rmaps_base_oversubscribe=1
fi

export PATH="$SOLVER_PREFIX/bin:$LIGGGHTS_PREFIX/bin:$SHOTCRETE_VENV/bin:$SHOTCRETE_ROOT/scripts:$PATH"
export LD_LIBRARY_PATH="$SOLVER_PREFIX/lib:$LIGGGHTS_PREFIX/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export PYTHONPATH="$SHOTCRETE_ROOT:$SHOTCRETE_ROOT/scripts${PYTHONPATH:+:$PYTHONPATH}"
export VIRTUAL_ENV="$SHOTCRETE_VENV"
# Off-screen rendering for pyvista on headless machines.
export PYVISTA_OFF_SCREEN=true
