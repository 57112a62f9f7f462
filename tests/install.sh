#!/usr/bin/env bash
# An installed apogee works without its build tree (issue 17 item 6).
#
# `cargo install --path .` builds in a directory it then deletes; the binary must carry its
# FMU (src/fmu.rs, EMBEDDED). This test installs the CLI into a temporary root, reusing the
# release artifacts of target/ (`--target-dir target --offline --locked`: seconds, not a
# rebuild), then:
#
#  1. the installed binary holds no path to the build tree's FMU (target/fmu/), and no other
#     path into the build tree but source locations of generated code;
#  2. run from a directory outside the repository, with HOME, XDG_CACHE_HOME and TMPDIR
#     fresh empty directories, `apogee simulate --json` gives the same apogee as the in-tree
#     target/release/apogee (to 1e-9 m), and leaves those directories as empty as it found
#     them (it writes no cache, and the FMU it unpacks into TMPDIR is removed);
#  3. `--fmu PATH` still flies a given .fmu (a copy of the packaged one outside the tree).
#
# Run by scripts/test after `cargo test --workspace --release` (which builds target/release).
# Env: PYTHON (default python3) to compare the JSON files.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd -P)
py=${PYTHON:-python3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "tests/install.sh: FAIL: $*" >&2; exit 1; }

cargo build --release --quiet --bin apogee
in_tree="$repo/target/release/apogee"
start=$(date +%s.%N)
cargo install --path . --root "$work/root" --target-dir target --offline --locked --quiet
echo "cargo install: $("$py" -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" \
  "$start" "$(date +%s.%N)") s"
installed="$work/root/bin/apogee"
[ -x "$installed" ] || fail "cargo install wrote no $installed"

# 1. No path to the packaged FMU, and no other path into the build tree but the source
#    locations of generated code (fmi-sys's bindgen output, target/release/build/*/out/*.rs,
#    named in panic messages), which nothing reads at run time.
if grep -q -a -F "$repo/target/fmu" "$installed"; then
  fail "the installed binary contains the path of the build tree's FMU $repo/target/fmu"
fi
others=$(grep -a -o -E "$repo/[^[:cntrl:][:space:]\"']*" "$installed" \
  | grep -v -E "^$repo/target/release/build/[^/]+/out/[^/]+\.rs$" || true)
[ -z "$others" ] || fail "the installed binary contains paths into the build tree: $others"
# The check can fail: the tests of the build tree use its FMU's path (fmu::default_path),
# and their binaries contain it.
test_bins=$(find "$repo/target/release/deps" -maxdepth 1 -name 'fmu_host-*' -type f -executable)
if [ -n "$test_bins" ]; then
  for b in $test_bins; do
    grep -q -a -F "$repo/target/fmu" "$b" || fail "no build-tree path found in $b, which uses it"
  done
fi

# 2. Outside the repository, with fresh HOME, cache and temporary directories.
mkdir -p "$work/elsewhere" "$work/home" "$work/cache" "$work/tmp"
(cd "$work/elsewhere" && env HOME="$work/home" XDG_CACHE_HOME="$work/cache" TMPDIR="$work/tmp" \
  "$installed" simulate --json "$work/installed.json" >"$work/installed.out") \
  || fail "the installed apogee failed: $(cat "$work/installed.out")"
(cd "$work/elsewhere" && "$in_tree" simulate --json "$work/in-tree.json" >/dev/null)
for d in home cache tmp; do
  [ -z "$(ls -A "$work/$d")" ] || fail "apogee left files in its $d directory: $(ls -A "$work/$d")"
done

# 3. --fmu: a copy of the packaged FMU outside the tree flies the same rocket.
cp "$repo/target/fmu/Rocket3DOF.fmu" "$work/copy.fmu"
(cd "$work/elsewhere" && env HOME="$work/home" XDG_CACHE_HOME="$work/cache" TMPDIR="$work/tmp" \
  "$installed" simulate --fmu "$work/copy.fmu" --json "$work/copy.json" >/dev/null)
if (cd "$work/elsewhere" && "$installed" simulate --fmu "$work/missing.fmu" 2>"$work/missing.err"); then
  fail "--fmu with a missing file succeeded"
fi
grep -q -F "cannot load the FMU: $work/missing.fmu" "$work/missing.err" \
  || fail "--fmu missing.fmu: $(cat "$work/missing.err")"

"$py" - "$work" <<'PY'
import json, sys
work = sys.argv[1]
h = {k: json.load(open(f"{work}/{k}.json"))["apogee_m"] for k in ("installed", "in-tree", "copy")}
print(f"apogee_m: installed {h['installed']!r}, in-tree {h['in-tree']!r}, --fmu copy {h['copy']!r}")
for k in ("installed", "copy"):
    if not abs(h[k] - h["in-tree"]) <= 1e-9:
        sys.exit(f"tests/install.sh: FAIL: {k} {h[k]!r} m differs from the in-tree binary's {h['in-tree']!r} m")
PY
echo "tests/install.sh: ok"
