#!/bin/sh
# Install what is missing, then build and run the whole test suite twice: a normal build with
# warnings as errors, and the same code built with AddressSanitizer + UndefinedBehaviorSanitizer.
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh build-test -DTAXISIM_WERROR=ON
ctest --test-dir build-test --output-on-failure -j "$(nproc)"
echo "taxisim: the same suite under AddressSanitizer and UndefinedBehaviorSanitizer"
scripts/setup.sh build-asan -DTAXISIM_WERROR=ON -DTAXISIM_SANITIZE=ON
ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
