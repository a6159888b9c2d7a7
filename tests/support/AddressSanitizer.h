#pragma once

// SWARM_ADDRESS_SANITIZER is 1 in a build with AddressSanitizer, with either compiler: g++ defines
// __SANITIZE_ADDRESS__, clang 14 only answers __has_feature(address_sanitizer) (clang's
// AddressSanitizer documentation, "Conditional Compilation with __has_feature(address_sanitizer)").
// Tests that interpose malloc to count allocations skip counting there: ASan owns malloc.

#if defined(__SANITIZE_ADDRESS__)
#define SWARM_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SWARM_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef SWARM_ADDRESS_SANITIZER
#define SWARM_ADDRESS_SANITIZER 0
#endif
