#!/usr/bin/env python3
"""Every example case in a document parses: each fenced block opened with ```case is written to a
file of its own and given to `ffconform check`, which must accept them all.

    check_doc_examples.py FFCONFORM DOC [DOC...]

Exits 1 when a block is rejected (check's file:line:column names the block's file, and this script
maps it back to the document's line), or when a document has no ```case block at all (a rename of
the fence would otherwise make the test pass without checking anything)."""
import pathlib
import re
import subprocess
import sys
import tempfile


def blocks(doc: pathlib.Path):
    """(first line of the block's body in the document, body text) for each ```case block."""
    lines = doc.read_text(encoding="utf-8").splitlines()
    out, body, start = [], None, 0
    for i, line in enumerate(lines, 1):
        if body is None and re.fullmatch(r"\s*```case\s*", line):
            body, start = [], i + 1
        elif body is not None and re.fullmatch(r"\s*```\s*", line):
            out.append((start, "\n".join(body) + "\n"))
            body = None
        elif body is not None:
            body.append(line)
    if body is not None:
        sys.exit(f"{doc}:{start - 1}: ```case block is not closed")
    return out


def main() -> int:
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    ffconform, docs = sys.argv[1], [pathlib.Path(d) for d in sys.argv[2:]]
    status = 0
    with tempfile.TemporaryDirectory(prefix="ff_doc_examples_") as tmp:
        for doc in docs:
            found = blocks(doc)
            if not found:
                print(f"{doc}: no ```case example", file=sys.stderr)
                status = 1
                continue
            files = []
            for n, (line, text) in enumerate(found, 1):
                f = pathlib.Path(tmp) / f"{doc.stem}_line{line}.case"
                f.write_text(text, encoding="utf-8")
                files.append(str(f))
            r = subprocess.run([ffconform, "check", *files], capture_output=True, text=True)
            # check names each bad file as PATH:LINE:COL; map it back to the document's line.
            for m in re.finditer(r"_line(\d+)\.case:(\d+)(:\d+)?:(.*)", r.stderr):
                print(f"{doc}:{int(m.group(1)) + int(m.group(2)) - 1}:{m.group(4)}", file=sys.stderr)
            if r.returncode != 0:
                print(r.stderr, file=sys.stderr)
                status = 1
            print(f"{doc}: {len(found)} examples, check exit {r.returncode}")
    return status


if __name__ == "__main__":
    sys.exit(main())
