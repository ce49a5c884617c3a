// The bad-input table of docs/scenario.md, row by row: `relact check FILE` must exit 2 with
// exactly the one line the table documents (file:line:column first). The rows are read from
// the page itself, so the documentation cannot drift from what relact says.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../kernel/Subprocess.h"

namespace {

struct Row {
  std::string inputClass, file, message;
};

/// The backquoted texts of a table row, in order.
std::vector<std::string> codeSpans(const std::string& line) {
  std::vector<std::string> out;
  for (std::size_t open = line.find('`'); open != std::string::npos;) {
    const std::size_t close = line.find('`', open + 1);
    if (close == std::string::npos) break;
    out.push_back(line.substr(open + 1, close - open - 1));
    open = line.find('`', close + 1);
  }
  return out;
}

std::vector<Row> documentedRows() {
  std::ifstream page(RELACT_SOURCE_DIR "/docs/scenario.md");
  std::vector<Row> rows;
  bool inTable = false;
  for (std::string line; std::getline(page, line);) {
    if (line.rfind("| input class |", 0) == 0) {
      inTable = true;
      continue;
    }
    if (!inTable || line.rfind("|---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    const std::vector<std::string> spans = codeSpans(line);
    // The last two code spans are the file and the message (the class may quote code too).
    REQUIRE_MESSAGE(spans.size() >= 2, "a row needs `file` and `message`: " << line);
    rows.push_back({line.substr(2, line.find(" |", 2) - 2), spans[spans.size() - 2], spans.back()});
  }
  return rows;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    text.replace(at, from.size(), to), at += to.size();
  return text;
}

}  // namespace

TEST_SUITE("fuzz.bad_input") {
  TEST_CASE("every row of the bad-input table is what relact check says, on one line") {
    const std::string dir = RELACT_BAD_INPUT_DIR;
    const std::vector<Row> rows = documentedRows();
    REQUIRE(rows.size() >= 12);
    for (const Row& row : rows) {
      CAPTURE(row.inputClass);
      CAPTURE(row.file);
      relact::test::ProcessResult r =
          relact::test::runRelact({"check", dir + "/" + row.file, "--out", dir});
      CHECK(r.exitCode == 2);
      const std::string err = replaceAll(r.err, dir + "/", "");
      CHECK(err == "relact: " + row.message + "\n");
    }
  }
}
