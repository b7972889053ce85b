// A test library that claims a diddy ABI this host does not speak. The host must refuse it
// after reading abi_version and nothing else: every other field here is deliberately junk.
#include <diddy/component_abi.h>

namespace {
const diddy_component_descriptor descriptor = {DIDDY_COMPONENT_ABI_VERSION + 98, nullptr, nullptr, nullptr, nullptr};
}

extern "C" __attribute__((visibility("default"))) const diddy_component_descriptor* diddy_component_entry(void) {
    return &descriptor;
}
