#!/usr/bin/env python3
"""The include rules of docs/architecture.md, checked on every C++ file of the source tree.

  check_includes.py SOURCE_DIR            run the self-test, then check the tree; exit 1
                                          listing every violation
  check_includes.py --self-test           plant each kind of violation in a temporary tree and
                                          fail unless every one is reported (and a clean tree is not)

Rules (a violation is reported as path:line: what is included and which rule it breaks):
  sdk       sdk/include and sdk/src include the standard library, Eigen, relact/ and the SDK's own
            private headers only; sdk/testing/include may add doctest (sdk/testing/*.cpp is the
            harness's bridge to the kernel and is exempt).
  plugin    plugins/* and templates/* include the standard library, Eigen, relact/ (the SDK and its
            harness), doctest in their tests, and their own files only.
  simbody   Simbody's headers, and the kernel/world headers that include them, appear in
            kernel/world, tests/world and bench/world only.
  cyclone   Cyclone DDS's headers, and the kernel/share headers that include them, appear in
            kernel/share, tests/share and bench/share only.
  mcap      the MCAP wire format (record/McapBytes.h, an upstream mcap/ header, the magic bytes)
            appears in kernel/record, tests/record and bench/record only.
  yaml      yaml-cpp is included only by the parts that read YAML files (YAML_READERS).
"""
import fnmatch
import os
import re
import sys
import tempfile

SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".inl")
SKIPPED_DIRS = {".git", "node_modules", "corpus"}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')

# The C++17 standard library and its C compatibility headers.
STANDARD_HEADERS = set("""
algorithm any array atomic bitset cassert ccomplex cctype cerrno cfenv cfloat charconv chrono
cinttypes ciso646 climits clocale cmath codecvt complex condition_variable csetjmp csignal
cstdalign cstdarg cstdbool cstddef cstdint cstdio cstdlib cstring ctgmath ctime cuchar cwchar
cwctype deque exception execution filesystem forward_list fstream functional future
initializer_list iomanip ios iosfwd iostream istream iterator limits list locale map memory
memory_resource mutex new numeric optional ostream queue random ratio regex scoped_allocator set
shared_mutex sstream stack stdexcept streambuf string string_view strstream system_error thread
tuple type_traits typeindex typeinfo unordered_map unordered_set utility valarray variant vector
""".split())

SIMBODY = re.compile(r"^(Simbody\.h|SimTKcommon|SimTKmath|SimTKsimbody|simbody/|simmath/|Simmatrix)")
CYCLONE = re.compile(r"^(dds/|ddsc/|dds\.h$)")
YAML_CPP = re.compile(r"^yaml-cpp/")
MCAP_PRIVATE = re.compile(r"^(record/)?McapBytes\.h$|^mcap/")
MCAP_MAGIC = re.compile(r"\\x89MCAP")

SIMBODY_HOMES = ("kernel/world/", "tests/world/", "bench/world/")
CYCLONE_HOMES = ("kernel/share/", "tests/share/", "bench/share/")
MCAP_HOMES = ("kernel/record/", "tests/record/", "bench/record/")
# The parts that read YAML files, and their tests and fuzz entry points. sdk/src holds the SDK's
# config-file reader: its headers stay yaml-free (the sdk rule), its sources may use yaml-cpp.
YAML_READERS = ("kernel/core/*", "kernel/relational/RuleParser.*", "kernel/world/WorldSpec.*",
                "sdk/src/*", "fuzz/*", "tests/*", "bench/*")

# Known crossings, each with why it is there. An entry that no longer matches anything fails
# the check too, so that the list only shrinks: delete the entry when its include goes.
EXCEPTIONS = {
    ("plugins/KOMO/tests/KomoSolverTests.cpp", "TestArms.h"):
        "the solver suite shares the SDK kinematics suite's arm fixtures (tests/kinematics)",
    ("plugins/KOMO/tests/ProblemChecksTests.cpp", "TestArms.h"):
        "the solver suite shares the SDK kinematics suite's arm fixtures (tests/kinematics)",
    ("plugins/KOMO/tests/CollisionSamplingTests.cpp", "TestArms.h"):
        "the solver suite shares the SDK kinematics suite's arm fixtures (tests/kinematics)",
}


def source_files(root):
    for folder, dirs, files in os.walk(root):
        rel_folder = os.path.relpath(folder, root)
        dirs[:] = sorted(d for d in dirs if d not in SKIPPED_DIRS
                         and not (rel_folder == "." and d.startswith("build")))
        for name in sorted(files):
            if name.endswith(SOURCE_SUFFIXES):
                yield os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")


def includes(root, path):
    """(line number, '<' or '"', header) for every #include of the file, and the file's text."""
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
        text = f.read()
    found = []
    for number, line in enumerate(text.splitlines(), 1):
        m = INCLUDE.match(line)
        if m:
            found.append((number, m.group(1), m.group(2)))
    return found, text


def is_standard(header):
    return header in STANDARD_HEADERS


def is_eigen(header):
    return header.startswith(("Eigen/", "unsupported/Eigen/"))


def own_file(root, path, header, folder_root):
    """True when header resolves to a file inside folder_root (the including file's folder, the
    root itself, or its include/ and src/ folders)."""
    candidates = [os.path.dirname(path), folder_root, folder_root + "/include", folder_root + "/src"]
    for base in candidates:
        resolved = os.path.normpath(os.path.join(base, header)).replace(os.sep, "/")
        if (resolved == folder_root or resolved.startswith(folder_root + "/")) and \
                os.path.isfile(os.path.join(root, resolved)):
            return True
    return False


def top_folder(path, depth):
    return "/".join(path.split("/")[:depth])


def carriers(root, files, pattern, home):
    """Headers of the kernel part `home` that include, directly or through each other, a header
    matching pattern, named as they are included ("share/FactBridge.h")."""
    headers = {path[len("kernel/"):]: [h for _, _, h in includes(root, path)[0]]
               for path in files if path.startswith(home) and path.endswith((".h", ".hpp"))}
    part = home[len("kernel/"):]
    result = set()
    while True:
        grown = {name for name, included in headers.items()
                 if any(pattern.match(h) or h in result or part + h in result for h in included)}
        if grown == result:
            return result
        result = grown


def violations(root, exceptions):
    files = list(source_files(root))
    simbody_carriers = carriers(root, files, SIMBODY, "kernel/world/")
    cyclone_carriers = carriers(root, files, CYCLONE, "kernel/share/")
    found = []
    used_exceptions = set()

    def report(path, number, header, rule, why):
        if (path, header) in exceptions:
            used_exceptions.add((path, header))
            return
        found.append(f"{path}:{number}: includes {header}: {rule}: {why}")

    for path in files:
        file_includes, text = includes(root, path)
        in_sdk = path.startswith(("sdk/include/", "sdk/src/"))
        in_harness_header = path.startswith("sdk/testing/include/")
        in_plugin = path.startswith(("plugins/", "templates/"))
        for number, _, header in file_includes:
            if in_sdk or in_harness_header:
                allowed = (is_standard(header) or is_eigen(header) or header.startswith("relact/")
                           or (in_sdk and own_file(root, path, header, "sdk/src"))
                           or (in_harness_header and header.startswith("doctest/"))
                           or (path.startswith("sdk/src/") and YAML_CPP.match(header)))
                if not allowed:
                    report(path, number, header, "sdk",
                           "the SDK includes the standard library, Eigen and relact/ only")
            if in_plugin:
                folder = top_folder(path, 2)
                allowed = (is_standard(header) or is_eigen(header) or header.startswith("relact/")
                           or header.startswith("doctest/") or own_file(root, path, header, folder))
                if not allowed:
                    report(path, number, header, "plugin",
                           "a plugin includes the SDK, Eigen, the standard library and its own "
                           "files only")
            simbody_header = SIMBODY.match(header) or header in simbody_carriers
            if simbody_header and not path.startswith(SIMBODY_HOMES):
                report(path, number, header, "simbody", "Simbody stays in kernel/world")
            cyclone_header = CYCLONE.match(header) or header in cyclone_carriers
            if cyclone_header and not path.startswith(CYCLONE_HOMES):
                report(path, number, header, "cyclone", "Cyclone DDS stays in kernel/share")
            if MCAP_PRIVATE.match(header) and not path.startswith(MCAP_HOMES):
                report(path, number, header, "mcap", "the MCAP format stays in kernel/record")
            if YAML_CPP.match(header) and not any(fnmatch.fnmatch(path, g) for g in YAML_READERS):
                report(path, number, header, "yaml",
                       "yaml-cpp is for the parts that read YAML files (kernel/core, "
                       "RuleParser, WorldSpec, the SDK's config reader)")
        if not path.startswith(MCAP_HOMES):
            for number, line in enumerate(text.splitlines(), 1):
                if MCAP_MAGIC.search(line):
                    found.append(f"{path}:{number}: the MCAP magic: mcap: the MCAP format stays "
                                 "in kernel/record")
    for (path, header), why in sorted(exceptions.items()):
        if (path, header) not in used_exceptions:
            found.append(f"{path}: the listed exception for {header} ({why}) matches nothing "
                         "any more: delete it from EXCEPTIONS in tests/layering/check_includes.py")
    return found


# Each planted file, its text, and the rule its report must name.
PLANTED = [
    ("sdk/include/relact/Leaky.h", '#include "core/Kernel.h"\n', "sdk"),
    ("sdk/src/Leaky.cpp", "#include <boost/dll.hpp>\n", "sdk"),
    ("plugins/Leaky/Leaky.cpp", '#include "relational/Fact.h"\n', "plugin"),
    ("templates/plain/@NAME@.cpp", "#include <yaml-cpp/yaml.h>\n", "plugin"),
    ("kernel/core/UsesSimbody.cpp", "#include <Simbody.h>\n", "simbody"),
    ("kernel/core/UsesWorldInternals.cpp", '#include "world/Carrier.h"\n', "simbody"),
    ("kernel/cli/UsesCyclone.cpp", "#include <dds/dds.h>\n", "cyclone"),
    ("kernel/cli/UsesMcapBytes.cpp", '#include "record/McapBytes.h"\n', "mcap"),
    ("kernel/cli/WritesMcap.cpp", 'const char magic[] = "\\x89MCAP0\\r\\n";\n', "mcap"),
    ("kernel/planning/ReadsYaml.cpp", "#include <yaml-cpp/yaml.h>\n", "yaml"),
]
CLEAN = [
    ("sdk/include/relact/Fine.h", "#include <vector>\n#include <Eigen/Core>\n#include \"relact/World.h\"\n"),
    ("sdk/src/Fine.cpp", '#include "Private.h"\n#include <yaml-cpp/yaml.h>\n'),
    ("sdk/src/Private.h", "#include <cmath>\n"),
    ("plugins/Fine/Fine.cpp", '#include <relact/sdk.h>\n#include "Helper.h"\n'),
    ("plugins/Fine/Helper.h", "#include <string>\n"),
    ("plugins/Fine/tests/FineTests.cpp", '#include <doctest/doctest.h>\n#include "Helper.h"\n'),
    ("kernel/world/Carrier.h", "#include <Simbody.h>\n"),
    ("kernel/world/World.cpp", '#include "world/Carrier.h"\n#include <SimTKcommon.h>\n'),
    ("kernel/record/McapBytes.h", 'const char magic[] = "\\x89MCAP0\\r\\n";\n'),
    ("kernel/core/ReadsYaml.cpp", "#include <yaml-cpp/yaml.h>\n"),
]


def self_test():
    failures = []
    with tempfile.TemporaryDirectory() as root:
        def plant(entries):
            for path, text in entries:
                full = os.path.join(root, path)
                os.makedirs(os.path.dirname(full), exist_ok=True)
                with open(full, "w", encoding="utf-8") as f:
                    f.write(text)
        plant(CLEAN)
        clean_report = violations(root, {})
        if clean_report:
            failures.append("a clean tree was reported: " + "; ".join(clean_report))
        plant((path, text) for path, text, _ in PLANTED)
        report = violations(root, {})
        for path, _, rule in PLANTED:
            if not any(line.startswith(path + ":") and f": {rule}: " in line for line in report):
                failures.append(f"{path} (rule {rule}) was not reported")
        reported = {line.split(":")[0] for line in report}
        extra = reported - {path for path, _, _ in PLANTED}
        if extra:
            failures.append("reported files that break no rule: " + ", ".join(sorted(extra)))
    for failure in failures:
        print(f"check_includes.py --self-test: {failure}")
    if not failures:
        print(f"check_includes.py --self-test: all {len(PLANTED)} planted violations reported, "
              "the clean tree passes")
    return not failures


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return 0 if self_test() else 1
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[0])
        print("usage: check_includes.py SOURCE_DIR | --self-test")
        return 2
    # The check proves it can fail before it is believed: the planted tree first.
    if not self_test():
        return 1
    found = violations(argv[1], EXCEPTIONS)
    for line in found:
        print(line)
    print(f"layering: {len(found)} violation(s) in {argv[1]}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
