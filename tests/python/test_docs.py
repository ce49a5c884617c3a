"""The examples in docs/scripting.md and in the README's "Scripting" section: each ```python
block followed by a ```text block runs (from the repository root) and prints exactly that."""
import os
import re
import subprocess
import sys
import unittest

import harness
from harness import SOURCE

EXAMPLE = re.compile(r"```python\n(.*?)```\s*\n(?:[^`\n]*\n)*?```text\n(.*?)```", re.S)


def examples(text):
    return [(code, expected) for code, expected in EXAMPLE.findall(text)]


def section(text, heading):
    """The text under `## heading` up to the next `## `; '' if there is none."""
    match = re.search(rf"^## {re.escape(heading)}\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    return match.group(1) if match else ""


class DocsTest(unittest.TestCase):
    def run_example(self, code, expected):
        p = subprocess.run([sys.executable, "-c", code], cwd=SOURCE, capture_output=True,
                           text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout, expected, p.stderr)

    def check(self, path, text):
        found = examples(text)
        self.assertTrue(found, f"{path}: no ```python block with a ```text block after it")
        for code, expected in found:
            with self.subTest(path=path, code=code.splitlines()[0]):
                self.run_example(code, expected)

    def test_scripting_reference(self):
        path = os.path.join(SOURCE, "docs", "scripting.md")
        with open(path) as f:
            self.check(path, f.read())

    def test_readme_scripting_section(self):
        path = os.path.join(SOURCE, "README.md")
        with open(path) as f:
            self.check(path + ' "## Scripting"', section(f.read(), "Scripting"))


if __name__ == "__main__":
    harness.main("python docs")
