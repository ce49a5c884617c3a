#include <doctest/doctest.h>

#include <limits>
#include <string>

#include "relact/State.h"

TEST_SUITE("state_names") {
  TEST_CASE("every state's name reads back as that state") {
    for (int state = -2000; state <= 2000; ++state) {
      INFO(state);
      CHECK(relact::parseStateName(relact::stateName(state)) == state);
    }
    for (int state : {std::numeric_limits<int>::min(), std::numeric_limits<int>::max()})
      CHECK(relact::parseStateName(relact::stateName(state)) == state);
  }

  TEST_CASE("the named states and user states") {
    CHECK(relact::stateName(relact::CONFIGURE) == "configure");
    CHECK(relact::stateName(relact::MOVEERR) == "moveerr");
    CHECK(relact::stateName(243) == "s243");
    CHECK(relact::stateName(-3) == "s-3");
    CHECK(relact::parseStateName("conv") == relact::CONV);
    CHECK(relact::parseStateName("fileerr") == relact::FILEERR);
    CHECK(relact::parseStateName("s-3") == -3);
    CHECK(relact::isStateName("running"));
    CHECK(relact::isStateName("s7"));
  }

  TEST_CASE("what no state prints is no state name") {
    for (const char* text : {"", "s", "s-", "s07", "s-0", "s+7", "s1", "s0", "s-1", "S7", "s7x",
                             "Conv", "converged", "s2147483648", "s-2147483649",
                             "s99999999999", "KOMO"}) {
      INFO(text);
      CHECK_FALSE(relact::parseStateName(text));
      CHECK_FALSE(relact::isStateName(text));
    }
  }

  TEST_CASE("abort, error, fileerr and moveerr are the failures") {
    int failures = 0;
    for (int state = -10; state <= 10; ++state) failures += relact::isFailureState(state);
    CHECK(failures == 4);
    CHECK(relact::isFailureState(relact::ABORT));
    CHECK_FALSE(relact::isFailureState(relact::CONV));
    CHECK_FALSE(relact::isFailureState(relact::RUNNING));
  }
}
