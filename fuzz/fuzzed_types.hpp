#pragma once
// Which type an input is for: its first byte, modulo the number of types, indexes
// test::wire::AllTypes. The harness and the seed writer must agree on it.

#include "message_fields.hpp"

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

namespace fuzz {

inline constexpr std::size_t type_count = std::tuple_size_v<test::wire::AllTypes>;

// Calls f.template operator()<T>() for the type that `selector` picks.
template <class F>
void with_type(std::uint8_t selector, F&& f) {
    const std::size_t picked = selector % type_count;
    [&]<std::size_t... Index>(std::index_sequence<Index...>) {
        ((Index == picked ? f.template operator()<std::tuple_element_t<Index, test::wire::AllTypes>>() : void()), ...);
    }(std::make_index_sequence<type_count>{});
}

}  // namespace fuzz
