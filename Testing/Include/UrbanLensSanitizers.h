// SPDX-License-Identifier: BSD-3-Clause
// URBANLENS_UNDER_ASAN is 1 in a build with AddressSanitizer (GCC says so
// with __SANITIZE_ADDRESS__, clang only through __has_feature), whose
// allocator replaces glibc's malloc and so its tunables.
#ifndef UrbanLensSanitizers_h
#define UrbanLensSanitizers_h

#if defined(__SANITIZE_ADDRESS__)
#define URBANLENS_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define URBANLENS_UNDER_ASAN 1
#endif
#endif
#ifndef URBANLENS_UNDER_ASAN
#define URBANLENS_UNDER_ASAN 0
#endif

#endif
