# The relational machine: facts, the indexed fact store, rules and forward chaining (docs/facts-and-rules.md).
add_library(relact_relational STATIC
  ChangedFact.cpp
  Fact.cpp
  FactParser.cpp
  FactFileLoader.cpp
  FactPattern.cpp
  SymbolTable.cpp
  RelationalState.cpp
  Rule.cpp
  RuleSet.cpp
  RuleParser.cpp
  ForwardChainer.cpp)
add_library(relact::relational ALIAS relact_relational)
relact_kernel_include_root(relact_relational relational)
target_link_libraries(relact_relational PUBLIC relact::sdk relact_common yaml-cpp)
target_compile_features(relact_relational PUBLIC cxx_std_17)
