# Fact sharing over Cyclone DDS (docs/sharing.md), on the loopback interface only.
add_executable(share_tests main.cpp ShareTests.cpp LoopbackCyclone.cpp)
target_link_libraries(share_tests PRIVATE relact::kernel doctest::doctest)
add_test(NAME share COMMAND share_tests)
set_tests_properties(share PROPERTIES TIMEOUT 120)
