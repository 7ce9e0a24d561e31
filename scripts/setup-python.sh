#!/usr/bin/env bash
# Creates or refreshes the virtual environment .venv at the repository root with the pinned
# packages of requirements.txt and our package airship_cosim (python/: the fmpy master and the
# native engine, a PyO3 extension module that maturin builds from python/native and the library
# crate cosim/). Idempotent: each step is skipped when its stamp in .venv matches a hash of
# what it depends on (requirements.txt; the package's sources, Rust and Python build files).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="$root/.venv"
stamp="$venv/requirements.sha256"
wanted="$(sha256sum "$root/requirements.txt" | cut -d' ' -f1)"
native_stamp="$venv/airship_cosim.sha256"

# ecospy's bundled libecosc.so links against Debian's oneTBB runtime.
if ! ldconfig -p | grep -q 'libtbb\.so\.12 '; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libtbb12
fi

# A venv whose interpreter no longer runs (python3 moved or upgraded) is rebuilt.
if ! "$venv/bin/python" -c 'import sys' 2>/dev/null; then
    rm -rf "$venv"
    python3 -m venv "$venv"
fi

if [ "$(cat "$stamp" 2>/dev/null)" != "$wanted" ]; then
    "$venv/bin/python" -m pip install --disable-pip-version-check --quiet -r "$root/requirements.txt"
    echo "$wanted" > "$stamp"
    rm -f "$native_stamp"
fi

# Everything the extension module is built from: the workspace's Cargo files and the crates it
# compiles (the bindings, the library and the FMI export layer whose ABI types it uses), and
# the package's build configuration. The Python sources are installed editable: no rebuild.
native_wanted="$(cd "$root" && find Cargo.toml Cargo.lock python/pyproject.toml python/native cosim fmi2-export \
        -type f \( -name '*.rs' -o -name '*.toml' -o -name '*.c' -o -name '*.lock' -o -name '*.md' \) \
        -not -path '*/target/*' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$native_stamp" 2>/dev/null)" != "$native_wanted" ] \
        || ! "$venv/bin/python" -c 'import airship_cosim._native' 2>/dev/null; then
    # maturin (pinned in requirements.txt) as the PEP 517 backend, release profile, into the
    # workspace's target/ (cargo fetches the crates pinned in Cargo.lock); the backend runs the
    # maturin executable, so the venv's bin/ goes first on PATH.
    PATH="$venv/bin:$PATH" "$venv/bin/python" -m pip install --disable-pip-version-check --quiet --no-deps \
        --no-build-isolation -e "$root/python"
    echo "$native_wanted" > "$native_stamp"
fi
