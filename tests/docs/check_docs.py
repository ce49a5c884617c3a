"""The docs stand alone in a clone: README.md, docs/ and the templates never link to or name a
path outside the repository, never refer to a spec that is not shipped ("SPEC", "SPEC §N"),
every relative link points at a file that exists, and no documented `relact run` writes its
--events, --final-state or --out into the folder it runs in (the repository root). A code block that follows an
`<!-- example: PATH -->` line is PATH's text, verbatim (so the example a test builds is the one
the reader sees).

Usage: check_docs.py SOURCE_DIR   (exit 1 listing every problem as file:line: message)
"""
import os
import re
import sys

LINK = re.compile(r"\]\(([^)\s]+)\)")
# A path in backticks or a link that climbs out of where it is: ../x, ../../x.
CLIMB = re.compile(r"(?<![\w.])((?:\.\./)+[\w.\-/]*)")
SPEC = re.compile(r"\bSPEC\b")
HOME = re.compile(r"(?<![\w.])/(?:home|Users)/")
EXAMPLE = re.compile(r"<!--\s*example:\s*(\S+)\s*-->")
# An output of a documented command: it must not land in the repository root.
OUTPUT_FLAG = re.compile(r"--(?:events|final-state|out)\s+([^\s`]+)")


def docs(root):
    yield os.path.join(root, "README.md")
    for folder in ("docs", "templates"):
        for base, dirs, files in os.walk(os.path.join(root, folder)):
            dirs.sort()
            for name in sorted(files):
                if name.endswith((".md", ".cpp", ".h", ".yaml", ".txt")):
                    yield os.path.join(base, name)


def inside(root, path):
    root = os.path.realpath(root)
    return os.path.realpath(path) == root or os.path.realpath(path).startswith(root + os.sep)


def problems(root, path):
    rel = os.path.relpath(path, root)
    here = os.path.dirname(path)
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for number, line in enumerate(lines, 1):
        where = f"{rel}:{number}"
        if SPEC.search(line):
            yield f"{where}: refers to SPEC, which a clone does not have; write the contract out in docs/"
        if HOME.search(line):
            yield f"{where}: names a path on one machine: {line.strip()}"
        for match in CLIMB.finditer(line):
            target = match.group(1)
            # A path in a document is relative to the document, to the root (a command), or to
            # some file in the tree (a scenario's specs="../komo/x.yaml"): it must exist there.
            if not any(inside(root, os.path.join(d, target)) and os.path.exists(os.path.join(d, target))
                       for d in [here] + FOLDERS):
                yield f"{where}: names {target}, outside the repository"
        if path.endswith(".md") and "relact run " in line:
            for match in OUTPUT_FLAG.finditer(line):
                target = match.group(1)
                placeholder = "]" in target or target.split(".")[0].isupper()  # [--out DIR]
                if "/" not in target and not target.startswith("$") and not placeholder:
                    yield (f"{where}: the example writes {target} into the folder it runs in; "
                           "write into build/ or a scratch folder instead")
        if path.endswith(".md"):
            for match in LINK.finditer(line):
                target = match.group(1).split("#")[0]
                if not target or re.match(r"^[a-z]+://", target) or target.startswith("mailto:"):
                    continue
                full = os.path.join(here, target)
                if not inside(root, full):
                    yield f"{where}: links to {target}, outside the repository"
                elif not os.path.exists(full):
                    yield f"{where}: links to {target}, which does not exist"
        example = EXAMPLE.search(line)
        if example:
            yield from example_problems(root, rel, lines, number, example.group(1))


def example_problems(root, rel, lines, number, target):
    where = f"{rel}:{number}"
    source = os.path.join(root, target)
    if not os.path.isfile(source):
        yield f"{where}: the example {target} does not exist"
        return
    start = number  # lines[number] is the line after the marker
    if start >= len(lines) or not lines[start].startswith("```"):
        yield f"{where}: no code block right after the example marker"
        return
    end = start + 1
    while end < len(lines) and not lines[end].startswith("```"):
        end += 1
    shown = "\n".join(lines[start + 1:end]) + "\n"
    with open(source, encoding="utf-8") as f:
        if f.read() != shown:
            yield f"{where}: the code block differs from {target}; paste the file again"


FOLDERS = []


def main():
    root = os.path.abspath(sys.argv[1])
    for base, dirs, _ in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith((".", "build")))
        FOLDERS.append(base)
    found = [p for path in docs(root) for p in problems(root, path)]
    for p in found:
        print(p)
    checked = sum(1 for _ in docs(root))
    print(f"docs: {checked} files checked, {len(found)} problems")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
