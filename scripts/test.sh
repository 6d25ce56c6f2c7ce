#!/bin/sh
# Install what is missing, then test three ways:
#   1. a normal build (warnings as errors): the whole suite, valgrind and fault injection included;
#   2. a short fuzz run (20 s a harness, libFuzzer with ASan and UBSan, from tests/fuzz/corpus);
#   3. the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer.
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh build-test -DTAXISIM_WERROR=ON
ctest --test-dir build-test --output-on-failure -j "$(nproc)"
echo "taxisim: a short fuzz run of each harness"
scripts/fuzz.sh "${TAXISIM_FUZZ_SECONDS:-20}"
echo "taxisim: the same suite under AddressSanitizer and UndefinedBehaviorSanitizer"
scripts/setup.sh build-asan -DTAXISIM_WERROR=ON -DTAXISIM_SANITIZE=ON
ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
