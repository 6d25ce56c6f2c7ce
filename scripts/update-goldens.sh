#!/bin/sh
# Regenerates the golden frames under tests/golden/ on purpose: after a deliberate change to the
# renderer, the scene or a paper scenario, or on a new Mesa version. Review before committing:
#   git diff --stat tests/golden/ ; look at the changed PNGs ; then commit them with the change.
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh build-test -DTAXISIM_WERROR=ON
# accepted alternates (<tag>_1.png ...) were for the renderer that made the old goldens: they go
scripts/prune-golden-alternates.sh tests/golden
TAXISIM_UPDATE_GOLDENS=1 build-test/tests/test_render_golden
TAXISIM_UPDATE_GOLDENS=1 sh tests/cli/test_cards.sh build-test/taxisim "$(pwd)"
TAXISIM_UPDATE_GOLDENS=1 sh tests/cli/test_compare.sh build-test/taxisim "$(pwd)"
TAXISIM_UPDATE_GOLDENS=1 sh tests/cli/test_layout_goldens.sh build-test/taxisim "$(pwd)"
TAXISIM_UPDATE_GOLDENS=1 sh tests/cli/test_physics3_goldens.sh build-test/taxisim "$(pwd)"
TAXISIM_UPDATE_GOLDENS=1 sh tests/cli/test_plot.sh build-test/taxisim "$(pwd)"
git status --short tests/golden/ || true
