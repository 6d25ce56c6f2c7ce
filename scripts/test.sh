#!/bin/sh
# Install what is missing, build with warnings as errors, and run the whole test suite.
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh build-test -DTAXISIM_WERROR=ON
ctest --test-dir build-test --output-on-failure -j "$(nproc)"
