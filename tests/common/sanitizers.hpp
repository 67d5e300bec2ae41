#pragma once
// SEICHE_UNDER_SANITIZER: 1 in a build under a sanitizer (address, thread or memory; clang's
// __has_feature, GCC's macros), else 0.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SEICHE_UNDER_SANITIZER 1
#endif
#endif
#if !defined(SEICHE_UNDER_SANITIZER) && (defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__))
#define SEICHE_UNDER_SANITIZER 1
#endif
#ifndef SEICHE_UNDER_SANITIZER
#define SEICHE_UNDER_SANITIZER 0
#endif
