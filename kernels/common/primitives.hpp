// SPDX-License-Identifier: MIT
// The primitives of the translation unit's ISA: the header STRATA_KERNEL_PRIMITIVES names
// (kernels/<isa>/primitives.hpp, which includes those of the ISA it extends, down to the
// portable ones).  Every kernel header includes this one, so each is complete on its own once
// the translation unit has named its ISA (kernels/common/vector_types.hpp).
#pragma once

#ifndef STRATA_KERNEL_PRIMITIVES
#define STRATA_KERNEL_PRIMITIVES "kernels/common/portable_primitives.hpp"
#endif
#include STRATA_KERNEL_PRIMITIVES
