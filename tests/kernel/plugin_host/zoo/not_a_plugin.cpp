// A shared library that is not a Signwright plugin: it exports one unrelated function.
extern "C" __attribute__((visibility("default"))) int zoo_not_a_plugin_answer() {
  return 42;
}
