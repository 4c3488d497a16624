// A shared library without the entry symbol.
extern "C" __attribute__((visibility("default"))) int hebbsim_something_else() { return 42; }
