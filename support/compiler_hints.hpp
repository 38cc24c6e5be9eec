// The compiler hints of the hot paths, in one place: each expands to
// nothing where the compiler has no such attribute, so they change speed,
// never meaning.
//   FC_HOT_INLINE  inline, and always inlined: NS calls orient() some twenty
//                  times a grasp from a few hot loops, and GCC's size
//                  heuristics would otherwise keep it out of line;
//   FC_FLATTEN     inline every call inside the function: for a stage whose
//                  cost should be that of the kernel it runs (the static
//                  stage of kernels/evaluate.hpp);
//   FC_UNLIKELY    a branch the certified paths nearly never take (an
//                  uncertain sign), so the certain one stays straight-line.
#pragma once

#if defined(__GNUC__)
#define FC_HOT_INLINE inline __attribute__((always_inline))
#define FC_FLATTEN __attribute__((flatten))
#define FC_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
#define FC_HOT_INLINE inline
#define FC_FLATTEN
#define FC_UNLIKELY(x) (x)
#endif
