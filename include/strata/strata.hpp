// SPDX-License-Identifier: MIT
/// @file strata.hpp
/// Umbrella header: the whole public API of strata.
#pragma once

#include "strata/convert.hpp"
#include "strata/engine.hpp"
#include "strata/sampler.hpp"
#include "strata/sequences.hpp"
#include "strata/version.hpp"
