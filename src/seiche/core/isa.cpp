#include "seiche/core/isa.hpp"

// This file is compiled for baseline x86-64 (src/CMakeLists.txt): the SEICHE_BUILD_* macros
// below carry the instruction set of the rest of the build, as the compiler saw it there.

namespace seiche {

namespace {

struct Level {
  const char* name;
  bool compiled;
  const char* cpu_feature;  // __builtin_cpu_supports name
};

#if defined(__x86_64__) || defined(__i386__)
constexpr Level kLevels[] = {
    {"AVX-512", SEICHE_BUILD_AVX512 != 0, "avx512f"},
    {"AVX2+FMA", SEICHE_BUILD_AVX2 != 0, "avx2"},
    {"AVX", SEICHE_BUILD_AVX != 0, "avx"},
    {"SSE4.2", SEICHE_BUILD_SSE42 != 0, "sse4.2"},
};
#endif

bool cpu_has(const char* feature) {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  // __builtin_cpu_supports needs a string literal: one branch per name.
  const std::string f = feature;
  if (f == "avx512f") return __builtin_cpu_supports("avx512f");
  if (f == "avx2") return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (f == "avx") return __builtin_cpu_supports("avx");
  if (f == "sse4.2") return __builtin_cpu_supports("sse4.2");
#else
  static_cast<void>(feature);
#endif
  return false;
}

}  // namespace

std::string compiled_isa() {
  std::string arch = SEICHE_BUILD_MARCH;
  arch = arch.empty() ? "" : " (-march=" + arch + ")";
#if defined(__x86_64__) || defined(__i386__)
  for (const auto& l : kLevels)
    if (l.compiled) return l.name + arch;
  return "SSE2 (baseline x86-64)" + arch;
#else
  return "generic" + arch;
#endif
}

std::string cpu_isa() {
#if defined(__x86_64__) || defined(__i386__)
  for (const auto& l : kLevels)
    if (cpu_has(l.cpu_feature)) return l.name;
  return "SSE2 (baseline x86-64)";
#else
  return "unknown";
#endif
}

std::string isa_mismatch() {
#if defined(__x86_64__) || defined(__i386__)
  for (const auto& l : kLevels)
    if (l.compiled && !cpu_has(l.cpu_feature))
      return std::string("this seiche was built for ") + compiled_isa() + ", which this processor (" + cpu_isa() +
             ") lacks: build it here (`cmake --preset release`, which compiles for the host) or use the `portable` "
             "preset's binary (baseline x86-64)";
#endif
  return {};
}

}  // namespace seiche
