// Gives GMP (and MPFR, which allocates through GMP's functions) glibc's own
// allocator instead of AddressSanitizer's. Exact arithmetic allocates on
// nearly every operation, and ASan's allocator (stack capture, quarantine)
// made three quarters of a verdict_agreement run: with this the harness runs
// about four times as many inputs.
//
// What ASan no longer sees is only the limbs, which GMP and MPFR (not
// instrumented) read and write themselves, so ASan could not check those
// accesses anyway; the mpz/mpq/mpfr structs live in instrumented memory and
// stay checked. LeakSanitizer no longer sees a leaked limb array.
//
// Must be called before GMP allocates anything (LLVMFuzzerInitialize), so
// that no block is freed by another allocator than the one that made it.
#pragma once

#include <gmp.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>

extern "C" {
// glibc's allocator under its own names, which ASan does not intercept.
void* __libc_malloc(std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
}

namespace fc::fuzz {

namespace detail {
// As GMP's own allocator does, give up when memory runs out: GMP cannot
// handle a null block.
inline void* checked(void* p) {
  if (!p) {
    std::fprintf(stderr, "GNU MP: Cannot allocate memory (plain_gmp_allocator)\n");
    std::abort();
  }
  return p;
}
inline void* allocate(std::size_t size) { return checked(__libc_malloc(size)); }
inline void* reallocate(void* p, std::size_t, std::size_t size) { return checked(__libc_realloc(p, size)); }
inline void release(void* p, std::size_t) { __libc_free(p); }
}  // namespace detail

inline void use_plain_allocator_for_gmp() {
  mp_set_memory_functions(detail::allocate, detail::reallocate, detail::release);
}

}  // namespace fc::fuzz
