#pragma once
// The instruction set a build was compiled for, and the one the processor offers. A binary built
// for the host (-march=native, the default preset) may not run on an older processor; the
// `portable` preset builds for baseline x86-64 (docs/performance.md, "Builds for other machines").

#include <string>

namespace seiche {

// The widest vector extension the compiler was allowed to use, e.g. "AVX-512", "AVX2+FMA",
// "SSE2 (baseline x86-64)", with the -march it was built with.
std::string compiled_isa();

// The widest of those this processor supports (from CPUID), e.g. "AVX-512".
std::string cpu_isa();

// Empty when this processor runs every instruction the build may use; otherwise what is missing
// and what to do. Compiled for baseline x86-64 itself, so that it runs before anything else.
std::string isa_mismatch();

}  // namespace seiche
