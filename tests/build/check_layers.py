"""Checks that every source file of src/ includes only headers of its own library or of the
libraries that library links to: the layers of src/CMakeLists.txt are the architecture, and an
upward include (the particle state's layer reaching into the simulation's, say) fails here.

Each add_library(NAME files...) in src/CMakeLists.txt owns its files; a header without a .cpp of
its own belongs to the library whose files share its folder (a folder split between libraries,
as io/ is, must give each header a .cpp or a line in HEADER_HOMES below). A library may include
its own headers and those of every library it reaches through target_link_libraries (PUBLIC and
PRIVATE alike; targets outside src/ are ignored).

Usage: check_layers.py SOURCE_DIR    Exits 1 listing each violation, 0 when there is none.
"""

import collections
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)

# Header-only headers of a folder that more than one library shares (none today: every io/ and
# lune/ header has its .cpp), as "folder/name.hpp": "library".
HEADER_HOMES = {}


def commands(cmake_text, name):
    """The argument lists of every NAME(...) call, comments stripped."""
    text = re.sub(r"#[^\n]*", "", cmake_text)
    for match in re.finditer(rf"\b{name}\s*\(([^)]*)\)", text):
        yield match.group(1).split()


def layers(src):
    text = (src / "CMakeLists.txt").read_text()
    owned = {}
    for args in commands(text, "add_library"):
        library, files = args[0], [a for a in args[1:] if re.search(r"\.(cpp|hpp|inc)$", a)]
        for f in files:
            owned[f] = library
    links = collections.defaultdict(set)
    libraries = set(owned.values())
    for args in commands(text, "target_link_libraries"):
        target = args[0]
        links[target] |= {a for a in args[1:] if a in libraries}
    return owned, links, libraries


def reachable(library, links):
    seen, todo = {library}, [library]
    while todo:
        for nxt in links[todo.pop()]:
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def home(header, owned):
    """The library a header belongs to."""
    if header in HEADER_HOMES:
        return HEADER_HOMES[header]
    own = str(pathlib.PurePosixPath(header).with_suffix(".cpp"))
    if own in owned:
        return owned[own]
    folder = pathlib.PurePosixPath(header).parent
    homes = {lib for f, lib in owned.items() if pathlib.PurePosixPath(f).parent == folder}
    if len(homes) == 1:
        return homes.pop()
    return None  # unknown: reported


def main(source_dir):
    src = pathlib.Path(source_dir) / "src"
    owned, links, libraries = layers(src)
    problems = []
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".cpp", ".hpp", ".inc") or path.name.startswith("."):
            continue
        rel = str(path.relative_to(src).as_posix())
        library = owned.get(rel) or home(rel, owned)
        if library is None:
            problems.append(f"{rel}: belongs to no library of src/CMakeLists.txt")
            continue
        allowed = reachable(library, links)
        for header in INCLUDE.findall(path.read_text()):
            if not (src / header).exists():
                continue  # generated or outside src/
            target = home(header, owned)
            if target is None:
                problems.append(f"{rel}: includes {header}, which belongs to no one library")
            elif target not in allowed:
                problems.append(f"{rel} ({library}) includes {header} ({target}): "
                                f"{library} does not link {target}")
    for p in problems:
        print(p)
    print(f"{len(problems)} upward or unowned includes in {len(libraries)} libraries")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
