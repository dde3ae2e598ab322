"""Run control of the case scripts: what a step was made from, attempts, checkpoints.

``scripts/RunFunctions`` (sourced by every ``Allrun``) keeps one record per set-up step
and one ledger per case; this package is its Python side (``python -m runcontrol``):
naming the parameters that changed since a step ran (:mod:`runcontrol.params`).
"""
