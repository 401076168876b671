"""The output-folder rules of the C++ commands (docs/files.md), for the figure makers: a folder
is written only when it is new, empty, or an output of the same kind (its regolith-output.json
says so); an earlier output of that kind needs `overwrite`; a file, a device, `/`, `.` and the
current folder's parents are refused."""

import json
import os
import stat

MANIFEST = "regolith-output.json"
LOCK = ".regolith.lock"


class FolderError(ValueError):
    """The folder cannot take this output; the message names it and says why."""


def _bookkeeping(name):
    return name in (MANIFEST, LOCK) or (name.startswith(".") and ".tmp" in name)


def claim(path, kind, overwrite=False, option="--out"):
    """Checks `path` for an output of `kind`, creates it, writes its manifest and returns the
    absolute path. Raises FolderError before anything is written."""
    if not path:
        raise FolderError(f"{option}: an empty path names no folder")
    absolute = os.path.abspath(path)
    real = os.path.realpath(absolute)
    here = os.path.realpath(os.getcwd())
    if absolute == os.path.dirname(absolute):
        raise FolderError(f"{option} {path}: that is the root folder; name a folder of its own")
    if here == real or here.startswith(real.rstrip(os.sep) + os.sep):
        raise FolderError(f"{option} {path}: that is the current folder or one of its parents; "
                          "name a folder of its own for the output")
    manifest = None
    if os.path.lexists(absolute):
        mode = os.stat(absolute).st_mode
        if not stat.S_ISDIR(mode):
            what = "file" if stat.S_ISREG(mode) else "device" if (
                stat.S_ISCHR(mode) or stat.S_ISBLK(mode)) else "special file"
            raise FolderError(f"{option} {path}: exists and is not a folder (a {what}); "
                              "it is left alone")
        entries = [n for n in os.listdir(absolute) if not _bookkeeping(n)]
        manifest_path = os.path.join(absolute, MANIFEST)
        if os.path.exists(manifest_path):
            try:
                with open(manifest_path) as f:
                    manifest = json.load(f)
                existing = manifest["kind"]
            except (OSError, ValueError, KeyError, TypeError) as error:
                raise FolderError(f"{manifest_path}: not a readable regolith output manifest "
                                  f"({error}); the folder is left as it is") from None
            if existing != kind:
                raise FolderError(f"{option} {path}: holds a regolith {existing} output, not a "
                                  f"{kind} output; choose another folder")
            if entries and not overwrite:
                raise FolderError(f"{option} {path}: already holds a {kind} output; add "
                                  "--overwrite to replace it or choose another folder")
        elif entries:
            raise FolderError(
                f"{option} {path}: the folder is not empty and is not a regolith output (it "
                f"holds {sorted(entries)[0]}{' and more' if len(entries) > 1 else ''}); choose a "
                "new or empty folder: regolith never writes among files it did not write")
    os.makedirs(absolute, exist_ok=True)
    manifest = {"kind": kind, "complete": True, "files": [MANIFEST, "*.png", "*.pdf", "*.csv",
                                                            "*/*.png", "*/*.pdf"]}
    tmp = os.path.join(absolute, f".{MANIFEST}.tmp-{os.getpid()}")
    with open(tmp, "w") as f:
        json.dump(manifest, f, indent=2)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, os.path.join(absolute, MANIFEST))
    return absolute
