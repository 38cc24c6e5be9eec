// The number moves both shrinkers (planar fuzz/shrink.hpp, spatial
// fuzz/3d/shrink3.hpp) make: the size of a rational in bits, the simpler
// values one may try in its place, and the rescaling of a direction (or of
// all positions at once) to coprime integers, which keeps a grasp's verdict.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <vector>

namespace fc {

// The bit length of the numerator plus that of the denominator (0 counts 1).
std::size_t bit_length(const mpq_class& q);

// The values v may be replaced by, simplest first, each strictly smaller than
// v in bits: 0, +-1, the nearest integers, the signed power of two below |v|,
// the continued-fraction convergents, roundings to 1..60 significant bits.
std::vector<mpq_class> simpler_values(const mpq_class& v);

// Multiplies the numbers by the positive rational that makes them coprime
// integers (a direction's length does not matter to a cone or a normal, nor
// a common positive factor of all positions to the verdict). All zero: kept.
void to_coprime_integers(const std::vector<mpq_class*>& v);

}  // namespace fc
