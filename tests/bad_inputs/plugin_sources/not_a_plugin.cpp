// A shared library named like a plugin (librefinery_bad_not_a_plugin.so) with neither the
// ABI symbol nor a registration.
extern "C" int refinery_bad_inputs_not_a_plugin() {
  return 3;
}
