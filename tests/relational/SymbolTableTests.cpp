#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "relational/SymbolTable.h"

using namespace relact::internal;

TEST_CASE("interned symbols keep their ids and names while the table grows many times") {
  SymbolTable table;
  std::vector<const std::string*> names;
  for (int i = 0; i < 200000; ++i) {
    SymbolId id = table.intern("s" + std::to_string(i));
    REQUIRE(id == static_cast<SymbolId>(i));
    names.push_back(&table.name(id));
  }
  CHECK(table.size() == 200000);
  for (int i = 0; i < 200000; i += 7) {
    const std::string text = "s" + std::to_string(i);
    CHECK(table.find(text) == static_cast<SymbolId>(i));
    CHECK(table.intern(text) == static_cast<SymbolId>(i));  // no second id
    CHECK(&table.name(static_cast<SymbolId>(i)) == names[i]);  // the name did not move
    CHECK(table.name(static_cast<SymbolId>(i)) == text);
  }
  CHECK(table.find("s200000") == kNoSymbol);
  CHECK(table.find("") == kNoSymbol);
  CHECK(table.size() == 200000);
}
