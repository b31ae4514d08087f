// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/section/kernel_isa.h"

namespace driftstrip {

KernelIsa resolve_isa(KernelIsa requested) {
  if (requested == KernelIsa::kScalar) return KernelIsa::kScalar;
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  // Both requested and automatic run AVX2 only where the CPU has it (the kernels also use FMA).
  static const bool cpu_has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return cpu_has ? KernelIsa::kAvx2 : KernelIsa::kScalar;
#else
  return KernelIsa::kScalar;
#endif
}

const char* isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kAutomatic:
      return "automatic";
    case KernelIsa::kScalar:
      return "scalar";
    case KernelIsa::kAvx2:
      return "avx2";
  }
  return "unknown";
}

}  // namespace driftstrip
