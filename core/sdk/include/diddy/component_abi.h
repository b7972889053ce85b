/* The one C-level boundary between diddy-host and a component library.
 *
 * A component library exports exactly one symbol, diddy_component_entry, that returns
 * a descriptor. The host reads abi_version first and touches nothing else when it
 * differs, so the layout after that field may change between ABI versions.
 * Component authors never use this header directly: see register_component.hpp. */
#ifndef DIDDY_COMPONENT_ABI_H
#define DIDDY_COMPONENT_ABI_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raise on any change to the descriptor, to diddy::Component or to diddy::Context. */
#define DIDDY_COMPONENT_ABI_VERSION 5u

#define DIDDY_COMPONENT_ENTRY_SYMBOL "diddy_component_entry"

typedef struct diddy_component_descriptor {
    uint32_t abi_version;       /* always first: DIDDY_COMPONENT_ABI_VERSION when built */
    const char* name;           /* the default instance name */
    const char* version;        /* the component's own version, free text */
    /* Creates the component; context is a diddy::Context*. Returns a diddy::Component*.
     * May throw a C++ exception, which the host catches. */
    void* (*create)(void* context);
    void (*destroy)(void* component);
} diddy_component_descriptor;

typedef const diddy_component_descriptor* (*diddy_component_entry_function)(void);

#ifdef __cplusplus
}
#endif

#endif
