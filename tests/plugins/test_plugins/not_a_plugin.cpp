// An ordinary shared library: no ABI symbol, no registrations.
extern "C" int refinery_test_not_a_plugin() {
  return 7;
}
