#!/usr/bin/env bash
# Runs every test: installs what is missing, builds Release, then CTest
# (core unit tests, pvpython/pvbatch tests, MPI and client-server tests, GUI
# tests under Xvfb). Extra arguments go to ctest, e.g. scripts/test.sh -R core
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
gve_setup
cd "$GVE_BUILD"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --output-on-failure --timeout 600 "$@"
