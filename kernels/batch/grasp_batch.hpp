// Many planar three-contact grasps as a structure of arrays of doubles, the
// input of the batch force-closure test (kernels/batch/force_closure_batch.hpp).
//
// Lane i is the grasp whose contact c has point (x[c][i], y[c][i]), inward
// normal (nx[c][i], ny[c][i]) and friction coefficient mu[c][i]. Every value
// means its exact binary value (docs/input.md, "Batches of doubles"), as the
// Python module's float64 arrays do: a lane is the grasp of those rationals,
// so every policy sees the same input whether it gets the lane or that
// grasp. The three mu pointers may be one array (one mu a grasp).
//
// GraspBatch only views arrays it does not own; GraspBatchStorage owns them,
// filled from exact grasps that are doubles (exactly_doubles()).
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "corpus/grasp.hpp"

namespace fc {

// A pointer and a length, the C++17 stand-in for std::span.
template <class T>
struct Span {
  T* data = nullptr;
  std::size_t size = 0;
  Span() = default;
  Span(T* d, std::size_t n) : data(d), size(n) {}
  template <class Vector, class = decltype(std::declval<Vector&>().data())>
  Span(Vector& v) : data(v.data()), size(v.size()) {}  // NOLINT: implicit, like std::span
  T& operator[](std::size_t i) const { return data[i]; }
  T* begin() const { return data; }
  T* end() const { return data + size; }
};

struct GraspBatch {
  std::size_t size = 0;  // M, the lanes
  std::array<const double*, 3> x{}, y{}, nx{}, ny{}, mu{};
};

class GraspBatchStorage {
 public:
  // Appends lane `size()` from grasp g, which must be exactly doubles.
  void push_back(const Grasp& g);
  // Appends a lane given by its doubles (contact-major: x, y, nx, ny, mu).
  void push_back(const std::array<std::array<double, 5>, 3>& contacts);
  void clear();
  void reserve(std::size_t n);
  std::size_t size() const { return x_[0].size(); }
  GraspBatch view() const;

 private:
  std::array<std::vector<double>, 3> x_, y_, nx_, ny_, mu_;
};

// The double equal to q, if there is one (finite, exact).
bool exact_double(const mpq_class& q, double& out);
// Whether g is a three-contact grasp in normal form whose fifteen numbers are
// all doubles: then it is a lane of a batch.
bool exactly_doubles(const Grasp& g);

// Lane i as an exact grasp, written into `out` (its numbers reused, so a loop
// that converts lane after lane allocates little).
void lane_grasp(const GraspBatch& b, std::size_t i, Grasp& out);

}  // namespace fc
