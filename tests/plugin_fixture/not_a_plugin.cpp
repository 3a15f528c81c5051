// A shared library without the neuroevo entry point.
extern "C" __attribute__((visibility("default"))) int some_other_library_function() {
  return 42;
}
