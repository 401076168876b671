"""Checks a built binary for AVX code that leaves the vector registers' upper halves dirty.

A function that uses ymm or zmm registers must clear their upper halves (vzeroupper) before it
calls other code or returns: the engine's baseline code is SSE, whose legacy encodings merge into
those registers and run several times slower while the halves are dirty (core/vector_clones.hpp:
GCC 12 left the vzeroupper out on some paths of a version that called a baseline helper, and the
lune's shell gravity went from 2 % to 12 % of a step). This walks each such function's control
flow in `objdump -d` output, from its entry with the halves clean, and reports every call or
return that some path reaches with them dirty.

Usage: check_vector_registers.py BINARY [NAME_PATTERN]
Exits 1 if any function whose (mangled) name matches NAME_PATTERN (a regular expression, default
the engine's namespace) calls or returns dirty, 2 if objdump is missing or fails.
"""

import re
import shutil
import subprocess
import sys

FUNCTION = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSTRUCTION = re.compile(r"^\s+([0-9a-f]+):\t(\S+)\s*(.*)$")
TARGET = re.compile(r"^([0-9a-f]+) <")


def functions(disassembly):
    """Yields (name, [(address, mnemonic, operands)]) for each function of the listing."""
    name, body = None, []
    for line in disassembly.splitlines():
        header = FUNCTION.match(line)
        if header:
            if name is not None:
                yield name, body
            name, body = header.group(2), []
            continue
        instruction = INSTRUCTION.match(line)
        if instruction and name is not None:
            body.append((int(instruction.group(1), 16), instruction.group(2), instruction.group(3)))
    if name is not None:
        yield name, body


def dirty_exits(body):
    """The calls and returns of one function that a path reaches with dirty upper halves."""
    index = {address: i for i, (address, _, _) in enumerate(body)}
    reached_dirty = [False] * len(body)
    reached = [False] * len(body)
    found = set()
    pending = [(0, False)] if body else []
    while pending:
        i, dirty = pending.pop()
        while i < len(body):
            if reached[i] and (reached_dirty[i] or not dirty):
                break  # this path adds nothing new from here
            reached[i] = True
            reached_dirty[i] = reached_dirty[i] or dirty
            address, mnemonic, operands = body[i]
            if mnemonic in ("vzeroupper", "vzeroall"):
                dirty = False
            elif "ymm" in operands or "zmm" in operands:
                dirty = True
            if mnemonic.startswith("ret"):
                if dirty:
                    found.add((address, "return"))
                break
            if mnemonic.startswith("call") and dirty:
                found.add((address, "call " + operands.split("<")[-1].rstrip(">")))
            if mnemonic.startswith("j"):
                target = TARGET.match(operands)
                if target and int(target.group(1), 16) in index:
                    pending.append((index[int(target.group(1), 16)], dirty))
                if mnemonic == "jmp":
                    break  # (a jump through a register or to another function ends the path)
            i += 1
    return sorted(found)


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    binary = argv[1]
    pattern = re.compile(argv[2] if len(argv) == 3 else r"regolith")
    objdump = shutil.which("objdump")
    if objdump is None:
        print("check_vector_registers: objdump (binutils) not found", file=sys.stderr)
        return 2
    result = subprocess.run([objdump, "-d", "--no-show-raw-insn", binary],
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        print(f"check_vector_registers: objdump failed on {binary}: {result.stderr.strip()}",
              file=sys.stderr)
        return 2
    checked, failures = 0, 0
    for name, body in functions(result.stdout):
        if not pattern.search(name):
            continue
        if not any("ymm" in operands or "zmm" in operands for _, _, operands in body):
            continue
        checked += 1
        for address, what in dirty_exits(body):
            failures += 1
            print(f"{binary}: {name} at {address:#x}: {what} with the upper halves dirty")
    print(f"check_vector_registers: {checked} functions with AVX code in {binary}, "
          f"{failures} dirty calls or returns")
    if checked == 0:
        print("check_vector_registers: no AVX code found: is this the engine's binary?",
              file=sys.stderr)
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
