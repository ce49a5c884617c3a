// A shared library that registers no activity: the loader must refuse it.
extern "C" __attribute__((visibility("default"))) int relact_not_an_activity() { return 1; }
