#!/usr/bin/env python3
"""No layer includes a layer above it.

The layer graph is the one the build links (vekta_layer() in src/CMakeLists.txt writes it to
BUILD/layers.txt as tab-separated "name directory dependency..." lines). A file of layer L may include headers
of L and of every layer reachable from L's dependencies; any other quoted include of a layer's
folder ("stokes/...", "instrument/...") is reported with its file and line, and the exit code is 1.
The link check (vekta_layer_check_*) catches upward calls; this catches upward uses of
header-only code, which links either way.

Usage: check_layers.py BUILD/layers.txt
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+["<]([a-z_]+)/[^">]+[">]')


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    layers = {}
    for line in pathlib.Path(argv[1]).read_text().splitlines():
        if line.strip():
            name, directory, *deps = [f for f in line.split("\t") if f]
            layers[name] = (pathlib.Path(directory), deps)
            if not layers[name][0].is_dir():
                print(f"{argv[1]}: layer {name}: no directory {directory}", file=sys.stderr)
                return 2

    def below(name, seen=None):
        seen = set() if seen is None else seen
        for dep in layers[name][1]:
            if dep not in seen:
                seen.add(dep)
                below(dep, seen)
        return seen

    folder_layer = {directory.name: name for name, (directory, _) in layers.items()}
    bad = files = 0
    for name, (directory, _) in sorted(layers.items()):
        allowed = below(name) | {name}
        for path in sorted(list(directory.glob("*.hpp")) + list(directory.glob("*.cpp"))):
            files += 1
            for number, text in enumerate(path.read_text().splitlines(), 1):
                m = INCLUDE.match(text)
                if not m or m.group(1) not in folder_layer:
                    continue
                target = folder_layer[m.group(1)]
                if target not in allowed:
                    print(f"{path}:{number}: layer {name} includes layer {target}, which is not "
                          f"below it (below {name}: {', '.join(sorted(allowed - {name})) or 'none'})")
                    bad += 1
    checked = ", ".join(sorted(layers))
    print(f"{len(layers)} layers, {files} files checked ({checked}): {bad} upward include(s)")
    if files == 0:
        print("no files found: the graph names no source", file=sys.stderr)
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
