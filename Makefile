# shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying.
# `make run` and `make test` work on a fresh Debian 12 machine (as root): each pulls
# in `make deps` (system packages, LIGGGHTS, headers, venv; cached) and `make build`.
# SPDX-License-Identifier: GPL-3.0-or-later

SHELL := /bin/bash
ENV := source scripts/env.sh
CASE ?= cases/shotcrete
# MPI ranks of `make run`: 2 on a machine with two or more cores, else serial.
NP ?= $(shell [ "$$(nproc)" -ge 2 ] && echo 2 || echo 1)
PYTEST_ARGS ?=

.PHONY: deps build test test-fast run report lint clean-cache

deps:
	scripts/deps.sh

build: deps
	scripts/build_solver.sh

test: build
	$(ENV) && python -m pytest $(PYTEST_ARGS)

# The inner loop (README, "Tests"): the import graph and packaging, the output-format readers,
# post-processing units, parameter checks, and one synthetic report run end to end.
TEST_FAST := tests/test_import_graph.py tests/test_packaging.py tests/test_atomic.py \
	tests/test_postprocessing_formats.py tests/test_postprocessing_particles.py \
	tests/test_postprocessing_collisions.py tests/test_postprocessing_rebound.py \
	tests/test_postprocessing_momentum.py tests/test_seed000_deposit.py \
	tests/test_seed000_accelerator.py tests/test_coupling_checks.py tests/test_timestep_guard.py \
	tests/test_studies_stiff.py tests/test_report_window.py tests/test_report_strict.py \
	tests/test_report_synthetic.py tests/test_scene.py tests/test_coupling_log.py \
	tests/test_report_schema.py tests/test_air_window_means.py tests/test_studies_replicates.py \
	--deselect tests/test_report_synthetic.py::test_corrupt_input_names_the_file_and_keeps_no_partial_report
test-fast: build
	$(ENV) && python -m pytest $(TEST_FAST) $(PYTEST_ARGS)

# Resumes an interrupted run and skips what is up to date; FRESH=1 starts over.
run: build
	$(ENV) && $(CASE)/Allrun -np $(NP) $(if $(FRESH),-fresh)

report: deps
	$(ENV) && python -m postprocessing report $(CASE)

lint: deps
	$(ENV) && ruff check . && ruff format --check .

# Remove every built thing (the next make deps is a cold one).
clean-cache:
	$(ENV) && rm -rf "$$SHOTCRETE_CACHE"
