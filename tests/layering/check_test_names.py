#!/usr/bin/env python3
"""One test naming style (docs/architecture.md, "Where a new thing goes").

  check_test_names.py CTEST SOURCE_DIR BUILD_DIR

ctest names are `area.topic` in lower case with dots (`world.contact`, `fuzz.bad_input`); a
plugin's keep its type's case (`plugin.KOMO.solver`, `plugin.runTrajectory.isolated`). C++ test
files are `<Topic>Tests.cpp`: no `test_foo.cpp`, no `FooTest.cpp`. A self-test on planted names
runs first, so the check is known to fail.
"""
import os
import re
import subprocess
import sys

AREA_TOPIC = re.compile(r"^[a-z]+(\.[a-z0-9_]+)+$")
PLUGIN = re.compile(r"^plugin\.[A-Za-z][A-Za-z0-9]*(\.[a-z0-9_]+)*$")
BAD_FILE = re.compile(r"^(test_.*|.*[a-z0-9]Test)\.(cpp|cc|h)$")
TEST_FOLDERS = ("tests", "plugins", "templates", "sdk/testing")


def bad_test_name(name):
    return not (AREA_TOPIC.match(name) or PLUGIN.match(name))


def bad_files(root):
    found = []
    for folder in TEST_FOLDERS:
        for base, dirs, files in os.walk(os.path.join(root, folder)):
            dirs[:] = sorted(d for d in dirs if d != "node_modules")
            for name in sorted(files):
                if BAD_FILE.match(name):
                    found.append(os.path.relpath(os.path.join(base, name), root))
    return found


def ctest_names(ctest, build_dir):
    listing = subprocess.run([ctest, "--test-dir", build_dir, "-N"], capture_output=True,
                             text=True, check=True).stdout
    return re.findall(r"^\s*Test\s+#\d+: (\S+)", listing, re.MULTILINE)


def self_test():
    good = ["world.contact", "fuzz.bad_input", "plugin.KOMO.solver", "plugin.runTrajectory.isolated",
            "layering.includes"]
    bad = ["KOMO", "relational_tests", "python_session", "kernel", "World.spec", "viewer.read-mcap",
           "plugin.KOMO.Solver"]
    failures = [f"'{n}' was refused" for n in good if bad_test_name(n)]
    failures += [f"'{n}' was accepted" for n in bad if not bad_test_name(n)]
    for name, expected in [("test_world.cpp", True), ("SolverTest.cpp", True),
                           ("SolverTests.cpp", False), ("TestArms.h", False), ("main.cpp", False)]:
        if bool(BAD_FILE.match(name)) != expected:
            failures.append(f"file name '{name}' was {'accepted' if expected else 'refused'}")
    for failure in failures:
        print(f"check_test_names.py self-test: {failure}")
    return not failures


def main(argv):
    if len(argv) != 4:
        print("usage: check_test_names.py CTEST SOURCE_DIR BUILD_DIR")
        return 2
    if not self_test():
        return 1
    ctest, root, build_dir = argv[1:]
    problems = [f"ctest name '{n}': use area.topic in lower case with dots (plugin.<Type>.topic)"
                for n in ctest_names(ctest, build_dir) if bad_test_name(n)]
    problems += [f"{path}: name test files <Topic>Tests.cpp" for path in bad_files(root)]
    for problem in problems:
        print(problem)
    print(f"test names: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
