// A test library that is a perfectly good shared library, but no diddy component.
extern "C" __attribute__((visibility("default"))) int not_a_component_answer(void) { return 42; }
