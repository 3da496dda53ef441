// SPDX-License-Identifier: MIT
// The halton family: halton, hammersley and their Zaremba (folded) forms.  One prime base per
// column, the same pattern in every pixel, randomized per pixel and column.
#pragma once

#include "kernels/samplers/radical_inverse/plan.hpp"
#include "samplers/family.hpp"

#include <vector>

namespace strata::samplers::radical_inverse {

inline constexpr uint32_t halton_modes = randomize_bit(randomize_mode::standard) |
                                         randomize_bit(randomize_mode::none) |
                                         randomize_bit(randomize_mode::scramble) |
                                         randomize_bit(randomize_mode::rotate);

/// Every row says the same of the randomize modes.
constexpr sampler_prose prose_of(sampler_kind kind) noexcept {
    return {.kind = kind,
            .standard = "random affine digit permutations, offsets one word's digits",
            .raw = "none: the raw pattern in every pixel",
            .scramble = "random affine digit permutations",
            .rotate = "Cranley-Patterson rotation"};
}

/// Whether a mode permutes digits (the default and `scramble`) rather than rotating.
constexpr bool digit_scrambled(randomize_mode mode) noexcept {
    return mode == randomize_mode::standard || mode == randomize_mode::scramble;
}

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::halton, .name = "halton", .randomize_modes = halton_modes},
        {.kind = sampler_kind::hammersley, .name = "hammersley", .randomize_modes = halton_modes},
        {.kind = sampler_kind::halton_zaremba,
         .name = "halton-zaremba",
         .randomize_modes = halton_modes},
        {.kind = sampler_kind::hammersley_zaremba,
         .name = "hammersley-zaremba",
         .randomize_modes = halton_modes},
    };
    static constexpr sampler_prose prose[] = {
        prose_of(sampler_kind::halton), prose_of(sampler_kind::hammersley),
        prose_of(sampler_kind::halton_zaremba), prose_of(sampler_kind::hammersley_zaremba)};
    using policies = kernels::radical_inverse::policies;

    struct plan {
        bool hammersley = false;           ///< Column 0 is s / N.
        bool folded = false;               ///< Zaremba's folded radical inverse.
        std::vector<uint32_t> column_base; ///< The prime of each column (0 = s / N).
    };
    static plan make_plan(const film_basics& film);
    /// The base of a position: a film column's from the plan, a draw's past them (0 = s / N).
    static uint32_t base_of(const plan& p, uint32_t position) noexcept;
    static uint32_t value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p);
    /// The family packs the lowest primes onto the columns present: there must be enough.
    static void check_layout(const sampler_traits& row, const film_config& film,
                             const sample_layout& layout);
};

} // namespace strata::samplers::radical_inverse
