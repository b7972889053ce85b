#pragma once
// The one line that turns a diddy::Component subclass into a loadable component:
//
//     DIDDY_REGISTER_COMPONENT(my_robot::Magnetometer, "magnetometer", "1.0.0")
//
// It defines the library's entry symbol; put it in exactly one source file of the library.

#include "diddy/component.hpp"
#include "diddy/component_abi.h"

#define DIDDY_REGISTER_COMPONENT(ComponentClass, component_name, component_version)                       \
    namespace {                                                                                            \
    void* diddy_create_component(void* context) {                                                          \
        return static_cast<::diddy::Component*>(new ComponentClass(*static_cast<::diddy::Context*>(context))); \
    }                                                                                                      \
    void diddy_destroy_component(void* component) { delete static_cast<::diddy::Component*>(component); }  \
    const diddy_component_descriptor diddy_descriptor = {                                                  \
        DIDDY_COMPONENT_ABI_VERSION, component_name, component_version, diddy_create_component,            \
        diddy_destroy_component};                                                                          \
    }                                                                                                      \
    extern "C" __attribute__((visibility("default"))) const diddy_component_descriptor*                    \
    diddy_component_entry(void) {                                                                          \
        return &diddy_descriptor;                                                                          \
    }
