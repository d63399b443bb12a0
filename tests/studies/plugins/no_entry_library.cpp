// A shared library without the vsclab entry points.
extern "C" __attribute__((visibility("default"))) int some_function(void) { return 42; }
