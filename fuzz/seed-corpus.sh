#!/bin/sh
# Fills fuzz/corpus/<target>/ with the seed corpus for every fuzz target: the example
# scenes, every fixture (scenes and include files), the parity scenes, and the shared
# compatibility scenes (../shared/compat/scenes, beside the repository) when present.
# Files are named by their content's hash, as libFuzzer names what it finds, so running
# the script again adds nothing twice.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
compat=${COMPAT_SCENES:-$root/../shared/compat/scenes}
for target in parse check render; do
    out="$root/fuzz/corpus/$target"
    mkdir -p "$out"
    {
        find "$root/scenes" "$root/tests/fixtures" "$root/tests/parity" -type f \
            \( -name '*.scn' -o -name '*.pov' -o -name '*.inc' \)
        if [ -d "$compat" ]; then find "$compat" -maxdepth 1 -type f -name '*.pov'; fi
    } | while read -r file; do
        cp "$file" "$out/$(sha1sum "$file" | cut -c1-40)"
    done
    echo "$target: $(ls "$out" | wc -l) seeds in fuzz/corpus/$target"
done
