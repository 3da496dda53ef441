// SPDX-License-Identifier: MIT
// Compile-time lists (of sampler families, of randomize policies) and the two ways shared code
// walks them: every entry, or the entry at a runtime index.  Templates only, so kernel
// translation units may include it: every instantiation is private to the caller's types.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace strata {

/// A list of types.
template <class... T>
struct type_list {
    static constexpr size_t size = sizeof...(T);
};

/// Call f(T{}, std::integral_constant<size_t, index>{}) for every type of the list, in order
/// (the index converts to size_t, and is a constant expression where one is needed).
template <class... T, class F>
constexpr void for_each_type(type_list<T...>, F&& f) {
    [&]<size_t... I>(std::index_sequence<I...>) {
        (f(T{}, std::integral_constant<size_t, I>{}), ...);
    }
    (std::index_sequence_for<T...>{});
}

/// Call f(T{}) for the type at `index`; false (f not called) when the index is past the end.
template <class... T, class F>
constexpr bool visit_type(type_list<T...>, size_t index, F&& f) {
    size_t i = 0;
    bool found = false;
    ((i++ == index ? (f(T{}), found = true) : false), ...);
    return found;
}

} // namespace strata
