"""The walk of one input through the package (issue 23): which of symstab's files a call
enters and how often control climbs back to a file it had left (a return across files),
for ``symstab.nyquist("(s + 3)/(s (s - 1))")`` and for its input step alone.

    python benchmarks/walk.py
"""

import sys
from pathlib import Path

import symstab
from symstab.input.parse import as_transfer_function

ROOT = Path(symstab.__file__).parent
LOOP = "(s + 3)/(s (s - 1))"


def walk(f, *args) -> tuple[list[str], int, list[str]]:
    """(files entered in order, climbs back, the sequence of files) of one call."""
    seq: list[str] = []
    stack: list[str] = []
    climbs = 0

    def profile(frame, event, arg):
        nonlocal climbs
        name = frame.f_code.co_filename
        if not name.startswith(str(ROOT)):
            return
        rel = str(Path(name).relative_to(ROOT))
        if event == "call":
            if not seq or seq[-1] != rel:
                seq.append(rel)
            stack.append(rel)
        elif event == "return" and stack:
            left = stack.pop()
            if stack and stack[-1] != left:
                climbs += 1
                seq.append(stack[-1])

    sys.setprofile(profile)
    try:
        f(*args)
    finally:
        sys.setprofile(None)
    return list(dict.fromkeys(seq)), climbs, seq


def main() -> None:
    symstab.nyquist(LOOP)  # imports and caches first: the walk of a warm call
    for what, f in (("nyquist", symstab.nyquist), ("input only", as_transfer_function)):
        files, climbs, seq = walk(f, LOOP)
        print(f"{what}: {len(files)} files entered, {climbs} climbs back")
        print("  " + " -> ".join(seq if what == "input only" else files))


if __name__ == "__main__":
    main()
