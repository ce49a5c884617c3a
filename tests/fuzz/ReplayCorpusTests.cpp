// Replays every saved fuzz input (fuzz/corpus/<target>/: the seeds, and each input that once
// crashed a parser) through the entry points the libFuzzer targets use, in the normal build,
// so that a crash once found and fixed stays fixed. A crash here aborts the suite; doctest
// names the test case, INFO the file.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "FuzzEntries.h"

namespace fs = std::filesystem;
using relact::internal::fuzz::entryNamed;

namespace {

std::vector<std::string> targets() {
  std::vector<std::string> out;
  std::istringstream list(RELACT_FUZZ_TARGET_LIST);  // "fact_text,rules_yaml,..."
  for (std::string t; std::getline(list, t, ',');) out.push_back(t);
  return out;
}

std::vector<std::uint8_t> bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t replay(const std::string& target) {
  auto entry = entryNamed(target);
  REQUIRE_MESSAGE(bool(entry), "no entry for " << target);
  const fs::path dir = fs::path(RELACT_FUZZ_CORPUS_DIR) / target;
  REQUIRE_MESSAGE(fs::is_directory(dir), "no corpus folder " << dir);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    INFO("replaying " << f.string());
    const std::vector<std::uint8_t> bytes = bytesOf(f);
    CHECK(entry(bytes.data(), bytes.size()) == 0);
  }
  return files.size();
}

}  // namespace

TEST_SUITE("fuzz.replay") {
  TEST_CASE("every target has a corpus and every saved input passes its entry point") {
    relact::internal::fuzz::setUp(RELACT_CONFIGS_DIR);
    const std::vector<std::string> all = targets();
    REQUIRE(all.size() >= 7);
    for (const std::string& target : all) {
      CAPTURE(target);
      CHECK(replay(target) > 0);
    }
  }

  TEST_CASE("an unknown target has no entry") {
    CHECK_FALSE(bool(entryNamed("no_such_target")));
  }
}
