// Built with refinery_add_plugin (so it has the ABI symbol) but registers nothing.
int refineryTestNothingRegistered() {
  return 42;
}
