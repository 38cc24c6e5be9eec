// The static filter of the positive-span kernel (positive_span3.hpp): plain
// double arithmetic and one constant error bound for its only sign, that of
// a wrench determinant, on the unit-size grasp the filtered policy prepares
// (kernels/static_filter_grasp.hpp), as predicates/static_filter_double.hpp
// does for NS-hom. Its own number type, because its bound is not NS-hom's:
// StaticFilterDouble's sign() bounds a torque, and a determinant is larger.
//
// The contract (kernels/static_filter_grasp.hpp establishes it): computed
// positions |x~| < 2 with |x~ - x| <= dP = 2^-51, computed edges |e~| < 2
// with |e~ - e| <= dE = 2^-47, x and e the exact values of the same
// power-of-two scaled grasp (the verdict is that grasp's). The kernel's only
// sign is sign(wrench_det(a, b, c)) of wrenches from primitive_wrenches(g)
// about (0, 0), in exactly this order of evaluation:
//   tau = (x - 0) ly - (y - 0) lx,    (fx, fy) = the edge,
//   det = a.tau (b.fx c.fy - b.fy c.fx) - b.tau (a.fx c.fy - a.fy c.fx)
//         + c.tau (a.fx b.fy - a.fy b.fx).
//
// Error model: u = 2^-53; each +, -, * commits at most u |result| (the
// subnormal term 2^-1074 per operation is below 2^-1000 of the margin left
// and is not written out; x - 0 is exact). Errors are against the exact
// values of the scaled grasp.
//   Force: |f~| < 2, error <= eF = 2^-47.
//   Torque: each product |x ly| <= 4.01, error <= |x| dE + |e~| dP + 4u
//     <= 2.01 * 2^-47 + 2 * 2^-51 + 2^-51 < 1.10 * 2^-46; the difference,
//     |tau~| <= 8: eT <= 2 * 1.10 * 2^-46 + 8u < 2.27 * 2^-46 = 0.57 * 2^-44.
//   Cross of two forces: each product <= 4.01, error <= 2.01 eF + 2 eF + 4u
//     < 1.02 * 2^-45; the difference, |c~| <= 8: eC <= 2.04 * 2^-45 + 8u
//     < 2.08 * 2^-45.
//   Term tau * c: |.| <= 64.2, error <= 8.01 eC + 8 eT + 64u
//     < (16.7 + 9.2 + 0.3) * 2^-45 = 26.2 * 2^-45.
//   Two sums: |partial| <= 128.4, |det| <= 192.6; error
//     <= 3 * 26.2 * 2^-45 + 128.4u + 192.6u < (78.6 + 0.5 + 0.8) * 2^-45
//     < 80 * 2^-45 < 2^-38.6.
//   kDet = 2^-37 (3.2x margin).
// A computed determinant beyond kDet in magnitude has the sign of the exact
// one; any other throws fc::Uncertain (an exact zero included: the next
// stage decides).
#pragma once

#include "kernels/cone_grasp.hpp"
#include "predicates/sign.hpp"
#include "predicates/static_filter_double.hpp"

namespace fc {

class SpanStaticDouble {
 public:
  static constexpr double kDet = 0x1p-37;

  SpanStaticDouble() = default;
  SpanStaticDouble(double v) : v_(v) {}  // NOLINT: implicit on purpose (NT(0))
  double value() const { return v_; }

  friend SpanStaticDouble operator+(SpanStaticDouble a, SpanStaticDouble b) { return a.v_ + b.v_; }
  friend SpanStaticDouble operator-(SpanStaticDouble a, SpanStaticDouble b) { return a.v_ - b.v_; }
  friend SpanStaticDouble operator*(SpanStaticDouble a, SpanStaticDouble b) { return a.v_ * b.v_; }

 private:
  double v_ = 0.0;
};

// The sign of a wrench determinant (the kernel's only sign), as above.
inline int sign(const SpanStaticDouble& x) {
  if (x.value() > SpanStaticDouble::kDet) return 1;
  if (x.value() < -SpanStaticDouble::kDet) return -1;
  throw Uncertain();
}

// The static filter's unit-size grasp in the span filter's number type.
inline ConeGrasp<SpanStaticDouble> span_static_grasp(const ConeGrasp<StaticFilterDouble>& g) {
  ConeGrasp<SpanStaticDouble> out;
  for (int i = 0; i < 3; ++i) {
    const auto& c = g.c[i];
    out.c[i] = {c.x.value(), c.y.value(), c.lx.value(), c.ly.value(), c.rx.value(), c.ry.value()};
  }
  return out;
}

}  // namespace fc
