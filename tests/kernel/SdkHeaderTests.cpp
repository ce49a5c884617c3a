// The SDK headers include only the standard library, Eigen and each other (issue 3).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace fs = std::filesystem;

TEST_CASE("SDK headers include only the standard library and Eigen") {
  const std::set<std::string> standard = {
      "algorithm", "atomic", "chrono", "cmath", "condition_variable", "cstddef", "cstdint", "exception",
      "functional", "initializer_list", "limits", "map", "memory", "mutex", "optional", "sstream", "stdexcept",
      "set", "string", "string_view", "thread", "type_traits", "utility", "variant", "vector"};
  std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  int headers = 0;
  for (const auto& entry : fs::directory_iterator(std::string(SOURCE_DIR) + "/sdk/include/relact")) {
    if (entry.path().extension() != ".h") continue;
    ++headers;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      std::string name = m[2];
      CAPTURE(entry.path().filename().string());
      CAPTURE(name);
      bool ok = (m[1] == "\"" && name.rfind("relact/", 0) == 0) || name.rfind("Eigen/", 0) == 0 ||
                standard.count(name) > 0;
      CHECK(ok);
    }
  }
  CHECK(headers >= 10);
}
