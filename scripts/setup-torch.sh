#!/usr/bin/env bash
# Installs the PyTorch that tch links against into ./.venv, once; with --fixtures also
# torch-geometric, which only the fixture scripts of runtime/learn need.
#
# tch 0.26 is written against PyTorch 2.13.0 exactly, so that version is pinned here. PyPI serves
# only the CUDA build for Linux (the CPU-only wheels live on another index that the project's
# machines cannot reach); its CUDA libraries come as separate wheels and are loaded only when a GPU
# is used, so the CPU runs that tests and CI make are unaffected.
set -euo pipefail
cd "$(dirname "$0")/.."

TORCH_VERSION=2.13.0
TORCH_GEOMETRIC_VERSION=2.8.1
VENV=.venv
PYTHON=${PYTHON_FOR_VENV:-python3}

with_fixtures=0
for arg in "$@"; do
  case "$arg" in
    --fixtures) with_fixtures=1 ;;
    *) echo "usage: $0 [--fixtures]" >&2; exit 2 ;;
  esac
done

installed_version() {
  # Prints the installed version of a distribution in the venv, or nothing.
  "$VENV/bin/python" -c "import importlib.metadata as m; print(m.version('$1'))" 2>/dev/null || true
}

if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi

if [ "$(installed_version torch)" = "$TORCH_VERSION" ]; then
  echo "setup-torch: torch $TORCH_VERSION already in $VENV"
else
  "$VENV/bin/python" -m pip install --disable-pip-version-check --quiet "torch==$TORCH_VERSION"
  echo "setup-torch: installed torch $(installed_version torch) in $VENV"
fi

# torch-sys reads a libtorch folder from LIBTORCH (.cargo/config.toml points it here): lay one out of
# links into the installed package, whose path names the Python version, and give it the
# build-version file torch-sys checks against the version tch expects.
# (Found without importing torch, which is slow and warns without NumPy.)
torch_dir=$("$VENV/bin/python" -c "import importlib.util, os
spec = importlib.util.find_spec('torch')
print(os.path.relpath(spec.submodule_search_locations[0], '$VENV/libtorch'))")
mkdir -p "$VENV/libtorch"
ln -sfn "$torch_dir/include" "$VENV/libtorch/include"
ln -sfn "$torch_dir/lib" "$VENV/libtorch/lib"
if [ "$(cat "$VENV/libtorch/build-version" 2>/dev/null)" != "$TORCH_VERSION" ]; then
  echo "$TORCH_VERSION" > "$VENV/libtorch/build-version"
fi

if [ "$with_fixtures" = 1 ]; then
  if [ "$(installed_version torch-geometric)" = "$TORCH_GEOMETRIC_VERSION" ]; then
    echo "setup-torch: torch-geometric $TORCH_GEOMETRIC_VERSION already in $VENV"
  else
    "$VENV/bin/python" -m pip install --disable-pip-version-check --quiet \
      "torch-geometric==$TORCH_GEOMETRIC_VERSION"
    echo "setup-torch: installed torch-geometric $(installed_version torch-geometric) in $VENV"
  fi
fi
