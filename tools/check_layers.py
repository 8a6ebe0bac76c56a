#!/usr/bin/env python3
"""Checks that every #include of navbox goes down the layers of README "Layout".

Each file belongs to the room of the longest path prefix in LAYERS. A file may
include a file of a lower layer, or of its own room; anything else is a layer
violation, reported as `file:line: ...`. Includes in <> (system and library
headers) and of headers generated into the build tree (no folder in the name)
are not navbox files and are not checked.

usage: tools/check_layers.py [ROOT]   (ROOT: the repository, default: this script's)
exit status: 0 no violation, 1 violations, 2 bad use
"""
import pathlib
import re
import sys

# (path prefix, layer, room): from the bottom up. A room may use the rooms of
# lower layers only.
LAYERS = [
    ("hal/", 1, "hal"),
    ("hal/mock/", 2, "hal/mock"),
    ("drivers/", 3, "drivers"),
    ("rt_core/", 4, "rt_core"),
    ("messages/", 5, "messages"),
    ("rt_core/link/", 6, "rt_core process"),
    ("rt_core/app/", 6, "rt_core process"),
    ("sim/", 7, "sim"),
    ("companion/", 8, "companion"),
    ("tools/", 8, "tools"),
    ("tests/", 9, "tests"),
]
SOURCE_SUFFIXES = {".hpp", ".cpp", ".h", ".c"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def room_of(path):
    """The (layer, room) of a repository-relative path, or None."""
    best = None
    for prefix, layer, room in LAYERS:
        if path.startswith(prefix) and (best is None or len(prefix) > len(best[0])):
            best = (prefix, layer, room)
    return None if best is None else best[1:]


def violations(root):
    found = []
    for file in sorted(root.rglob("*")):
        rel = file.relative_to(root).as_posix()
        if file.suffix not in SOURCE_SUFFIXES or not file.is_file() or room_of(rel) is None:
            continue
        layer, room = room_of(rel)
        for number, line in enumerate(file.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m or "/" not in m.group(1):
                continue
            target = m.group(1)
            target_room = room_of(target)
            if target_room is None:
                found.append(f"{rel}:{number}: includes \"{target}\", which is in no room of the layer table")
                continue
            target_layer, target_name = target_room
            if target_name == room or target_layer < layer:
                continue
            found.append(f"{rel}:{number}: {room} (layer {layer}) includes \"{target}\" of {target_name} "
                         f"(layer {target_layer}): a room may use only the rooms below it")
    return found


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1] in ("-h", "--help")):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    root = pathlib.Path(argv[1] if len(argv) == 2 else pathlib.Path(__file__).resolve().parent.parent)
    if not (root / "hal").is_dir():
        print(f"check_layers: {root} is not a navbox repository (no hal/ folder)", file=sys.stderr)
        return 2
    found = violations(root)
    for v in found:
        print(v)
    print(f"check_layers: {len(found)} layer violation(s)", file=sys.stderr if found else sys.stdout)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
