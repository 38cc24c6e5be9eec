// Asks for the limbs of every number of a grasp at once, before the exact
// stages read them one by one. Each of a grasp's rationals keeps its
// numerator and denominator limbs in blocks of their own on the heap, so a
// grasp out of cache is some thirty cache misses; read in turn, each waits
// for the one before (the decoding of each number branches on the last),
// and they were most of the small-integer stage's time on the corpus
// families. Prefetched together, the misses overlap.
#pragma once

#include <gmpxx.h>

#include "corpus/grasp.hpp"

namespace fc {

inline void prefetch_limbs(const mpq_class& q) {
  // GMP's public struct: _mp_d is the limb pointer mpz_limbs_read returns
  // (read here inline, a hint only: no limb is read through it).
  __builtin_prefetch(q.get_num_mpz_t()->_mp_d);
  __builtin_prefetch(q.get_den_mpz_t()->_mp_d);
}

inline void prefetch_limbs(const Grasp& g) {
  for (const Contact& c : g.contacts) {
    prefetch_limbs(c.x);
    prefetch_limbs(c.y);
    if (c.form == Contact::Form::Cone) {
      for (const mpq_class* q : {&c.lx, &c.ly, &c.rx, &c.ry}) prefetch_limbs(*q);
    } else {
      for (const mpq_class* q : {&c.nx, &c.ny, &c.mu}) prefetch_limbs(*q);
    }
  }
}

}  // namespace fc
