// Greeter's suite against the installed relact::testing: the harness library finds the bundled
// plugins of its installation (Timer), not of the folder this test runs from.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

TEST_CASE("Greeter greets next to the installation's bundled Timer") {
  relact::testing::HarnessOptions options;
  options.loadBundledPlugins = true;
  relact::testing::Harness h("kernel: { rate_hz: 100 }\n", {GREETER_PLUGIN}, options);
  h.fact("(Greeter){ who=\"harness\" }");
  h.fact("(Timer){ duration=0.1 }");
  CHECK(h.runUntil("(conv Timer)", 1.0));
  CHECK(h.isTrue("(greeted harness)"));
  CHECK(h.isTrue("(conv Greeter)"));
}
