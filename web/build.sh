#!/usr/bin/env bash
# Builds the browser app into web/dist: index.html, the JS glue (aspl_soccer.js), the
# module (aspl_soccer_bg.wasm), the trained policies it starts with and the demo replay.
# On a fresh machine it first installs what it needs: the wasm32-unknown-unknown target
# (rustup) and wasm-bindgen-cli at the exact version of the wasm-bindgen crate in Cargo.lock
# (cargo install).
#
#   web/build.sh          build (the cargo profile `web`: small, fat LTO)
#   web/build.sh --ci     build with the profile `web-ci` instead: no LTO, many codegen
#                         units, rendering and egui unoptimised (Cargo.toml): a few times
#                         faster to build, a larger and slower-drawing module (for tests)
#   web/build.sh --opt    also shrink the module with wasm-opt -Os (npm's binaryen; minutes
#                         here, so its output is cached by the input's hash)
#   web/build.sh --clippy lint the project's code as it compiles (clippy-driver as the
#                         workspace wrapper, warnings are errors): CI's wasm lint pass
#
# Then serve it: python3 -m http.server -d web/dist 8000  (and open http://127.0.0.1:8000)
set -euo pipefail
cd "$(dirname "$0")/.."

opt=0
clippy=0
profile=web
for a in "$@"; do
  case "$a" in
    --opt) opt=1 ;;
    --ci) profile=web-ci ;;
    --clippy) clippy=1 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "web/build.sh: unknown option $a (try --help)" >&2; exit 2 ;;
  esac
done

target=wasm32-unknown-unknown
if command -v rustup >/dev/null; then
  if ! rustup target list --installed | grep -qx "$target"; then
    echo "== rustup target add $target"
    rustup target add "$target"
  fi
else
  echo "== no rustup: the toolchain must already have the $target target"
fi

# The CLI must match the crate exactly, or the glue and the module disagree.
version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ -z "$version" ]; then
  echo "web/build.sh: no wasm-bindgen in Cargo.lock" >&2
  exit 1
fi
# cargo install puts it here, which need not be on PATH.
export PATH="$PATH:${CARGO_HOME:-$HOME/.cargo}/bin"
if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $version"; then
  echo "== cargo install wasm-bindgen-cli $version"
  # --locked fails (its lock names a crate version the registry lacks); without default
  # features it needs no TLS and no C compiler.
  cargo install wasm-bindgen-cli --version "=$version" --no-default-features
  if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $version"; then
    echo "web/build.sh: installed wasm-bindgen-cli $version, but \`wasm-bindgen --version\` says:" \
      "$(wasm-bindgen --version 2>&1 || true)" >&2
    exit 1
  fi
fi

echo "== cargo build --profile $profile --target $target --features web"
if [ "$clippy" = 1 ]; then
  # What `cargo clippy` does, on a real build: only the workspace's crates go through
  # clippy-driver (the dependencies, and the wasm-bindgen-cli install above, do not).
  RUSTC_WORKSPACE_WRAPPER="$(rustup which clippy-driver)" \
    CLIPPY_ARGS="-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__" \
    cargo build --locked --profile "$profile" --target "$target" --features web --bin aspl-soccer
else
  cargo build --locked --profile "$profile" --target "$target" --features web --bin aspl-soccer
fi
out_dir="${CARGO_TARGET_DIR:-target}/$target/$profile"

dist=web/dist
mkdir -p "$dist"
stage=$(mktemp -d "$dist/.stage.XXXXXX")
trap 'rm -rf "$stage"' EXIT
echo "== wasm-bindgen --target web"
wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section \
  --out-name aspl_soccer --out-dir "$stage" \
  "$out_dir/aspl-soccer.wasm"

if [ "$opt" = 1 ]; then
  binaryen=binaryen@132
  opt_flags=(-Os --strip-debug --enable-bulk-memory --enable-nontrapping-float-to-int
    --enable-reference-types --enable-sign-ext --enable-mutable-globals --enable-multivalue)
  # The cache key: the input, the tool's version and its flags.
  hash=$( (sha256sum < "$stage/aspl_soccer_bg.wasm"; echo "$binaryen ${opt_flags[*]}") \
    | sha256sum | cut -c1-32)
  cache="${XDG_CACHE_HOME:-$HOME/.cache}/aspl-soccer/wasm-opt"
  if [ -s "$cache/$hash.wasm" ]; then
    echo "== wasm-opt -Os (cached: $cache/$hash.wasm)"
  else
    echo "== wasm-opt -Os (npm binaryen; a few minutes)"
    mkdir -p "$cache"
    npx --yes -p "$binaryen" wasm-opt "${opt_flags[@]}" \
      -o "$cache/$hash.tmp.wasm" "$stage/aspl_soccer_bg.wasm"
    mv "$cache/$hash.tmp.wasm" "$cache/$hash.wasm"
  fi
  cp "$cache/$hash.wasm" "$stage/aspl_soccer_bg.wasm"
fi

cp web/index.html "$stage/index.html"
# The demo replay the page links to (?replay=replays/demo.replay.gz).
cp -r web/replays "$stage/replays"
# The trained policies the page starts with (src/front.rs, SITE_POLICIES): fetched, not
# compiled into the module.
mkdir -p "$stage/policies"
cp assets/policies/blue.policy.json.gz assets/policies/yellow.policy.json.gz "$stage/policies/"
# Replace the site one entry at a time (each a rename): the module and the glue (and any
# JS snippets of the bindings) first, the page that loads them last. A file is replaced by
# one rename; a folder (the bindings' snippets) is moved aside first.
for f in "$stage"/*; do
  name=$(basename "$f")
  [ "$name" = index.html ] && continue
  if [ -d "$f" ]; then
    rm -rf "${dist:?}/$name.old"
    if [ -e "$dist/$name" ]; then mv "$dist/$name" "$dist/$name.old"; fi
    mv "$f" "$dist/$name"
    rm -rf "${dist:?}/$name.old"
  else
    mv -f "$f" "$dist/$name"
  fi
done
mv -f "$stage/index.html" "$dist/index.html"

raw=$(stat -c %s "$dist/aspl_soccer_bg.wasm")
gz=$(gzip -9 -c "$dist/aspl_soccer_bg.wasm" | wc -c)
echo "== web/dist is ready: aspl_soccer_bg.wasm $((raw / 1000)) kB raw, $((gz / 1000)) kB gzip"
echo "   serve it: python3 -m http.server -d web/dist 8000"
