relact_add_activity(Timer SOURCES Timer.cpp)
if(RELACT_BUILD_TESTS)
  relact_add_activity_tests(Timer SOURCES tests/TimerTests.cpp ISOLATED)
endif()
