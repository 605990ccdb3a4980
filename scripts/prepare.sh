# Sourced by demo.sh and test.sh: installs what is missing and configures the cpu preset.
# Leaves the shell in the checkout's root.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
# ccache: hash paths relative to the checkout, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
bash scripts/install-deps.sh
cmake --preset cpu >/dev/null
