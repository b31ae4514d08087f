// SPDX-License-Identifier: GPL-3.0-or-later
// Which instruction set the section solver runs its panel kernels with (BemOptions::kernels).
#pragma once

namespace driftstrip {

/// Instruction sets of the panel kernels (Green-function panel integrals and the dense least-squares solve).
enum class KernelIsa {
  kAutomatic,  ///< the best the CPU supports: kAvx2 if the CPU has AVX2 and FMA and they were compiled in
  kScalar,     ///< the scalar reference implementation (any CPU)
  kAvx2,       ///< 4-lane AVX2 + FMA kernels; runs kScalar on a CPU (or a build) without them
};

/// @param[in] requested  what the caller asked for.
/// @return the instruction set that will run: kScalar or kAvx2, never kAutomatic.
KernelIsa resolve_isa(KernelIsa requested);

/// @param[in] isa  an instruction set.
/// @return its name: "automatic", "scalar" or "avx2".
const char* isa_name(KernelIsa isa);

}  // namespace driftstrip
