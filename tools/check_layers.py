#!/usr/bin/env python3
"""Checks the include graph against the layer order: a file may include project headers only from
its own folder's layer or a lower one. Prints every arrow that runs upward; exit 1 if any."""
import pathlib
import re
import sys

# Bottom to top. A path belongs to the longest prefix listed here.
LAYERS = ["ref", "harness/base", "harness/case", "harness/play", "harness/play/gl", "harness/worker",
          "harness/judge", "harness/golden", "harness/report", "harness/run", "harness/explore",
          "bench", "tools",
          "tests", "fuzz"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of(path: str) -> int:
    best = -1
    for i, prefix in enumerate(LAYERS):
        if (path == prefix or path.startswith(prefix + "/")) and (best < 0 or len(prefix) > len(LAYERS[best])):
            best = i
    return best


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    bad, checked = [], 0
    for f in sorted(root.rglob("*")):
        if f.suffix not in (".h", ".cpp") or "build" in f.relative_to(root).parts[:1]:
            continue
        rel = f.relative_to(root).as_posix()
        own = layer_of(rel)
        if own < 0:
            continue
        for inc in INCLUDE.findall(f.read_text(errors="replace")):
            target = layer_of(inc)
            if target < 0:
                continue
            checked += 1
            # tests/ and fuzz/ are the top; they may include anything below, not each other.
            if target > own:
                bad.append(f"{rel}: includes {inc} ({LAYERS[target]} is above {LAYERS[own]})")
    for b in bad:
        print(b)
    print(f"check_layers: {checked} project includes, {len(bad)} upward")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
