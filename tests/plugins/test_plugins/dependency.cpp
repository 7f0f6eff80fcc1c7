// A shared library that a test plugin links against but the loader cannot find (no rpath).
int refineryTestDependencyValue() {
  return 3;
}
