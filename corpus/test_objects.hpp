// The nine test objects of the paper's Sec. 4.2 (Fig. 6), rebuilt so that
// every contact sampled from them is an exact rational contact: each object
// is a closed boundary p(t), t in [0, 1), whose points AND inward normals are
// rational functions of t with rational coefficients, so a dyadic t gives an
// exact point and an exact normal (no sin/cos anywhere).
//
//   a-circle       r = 250; four quarter arcs, each the rational
//                  parametrisation ((1-u^2)/(1+u^2), 2u/(1+u^2)), u in [0,1),
//                  turned by exact quarter turns
//   b-ellipse      semi-axes 300 and 170: the affine image of a-circle's
//                  parametrisation; normal = inverse-transpose image
//   c-superellipse convex rounded rectangle: closed quadratic B-spline on 16
//                  integer points of |x/280|^4 + |y/200|^4 = 1
//   d-peanut       smooth non-convex (waist), closed quadratic B-spline, 16
//                  integer control points
//   e-blob         complex free-form, closed quadratic B-spline on 32 integer
//                  points of a polar curve with five Fourier terms
//   f-hook         complex free-form, C-shaped (not star-shaped), closed
//                  quadratic B-spline on 32 integer control points
//   g-star         smooth eight-armed star, closed quadratic B-spline on 16
//                  integer control points (radii 300 and 140 alternating)
//   h-hexagon      centrally symmetric hexagon (three pairs of parallel edges)
//   i-rectangle    500 x 300 rectangle (two pairs of parallel edges)
//
// Every object is centred near the origin, its boundary runs counterclockwise
// and its diameter lies in [200, 600]. t is split evenly among the object's
// pieces (quarter arcs, spline segments, polygon edges): piece i = floor(m*t)
// with local parameter s = m*t - i in [0, 1); m is a power of two except for
// the hexagon, so a dyadic t gives a dyadic s of almost the same size. As in
// the paper, t is uniform, not arc length: on a quarter arc the density of
// points per unit length varies 2:1 (dtheta/du = 2/(1+u^2)), and spline
// points crowd where the curve is slow (the star's tips).
//
// Normals. The exact normal direction is reduced to its primitive integer
// vector (a, b) and scaled by a power of two so that max(|a|, |b|) lies in
// [1/2, 1): near unit length as in the paper ("the normal direction of a
// contact point is a unit vector", which matters to kernels with absolute
// tolerances), with the smallest integers that state that direction over a
// power-of-two denominator.
//
// Sampling draws t = k / 2^32 with k the top 32 bits of one std::mt19937_64
// output (the standard fixes that engine's output sequence; no
// std::uniform_*_distribution, whose output is implementation-defined), so a
// seed gives the same contacts on every platform. A t on a polygon vertex
// (probability at most 2^-30 a draw) is rejected, counted and redrawn; evaluating a
// normal at a vertex throws, so it never happens silently.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "corpus/grasp.hpp"
#include "support/triples.hpp"

namespace fc {

using RationalPoint = std::pair<mpq_class, mpq_class>;

struct TestObject {
  enum class Kind {
    Conic,            // x^2/semi_x^2 + y^2/semi_y^2 = 1, four rational quarter arcs
    QuadraticSpline,  // closed uniform quadratic B-spline (C1: tangent continuous)
    Polygon,          // straight edges between vertices
  };

  std::string name;         // the paper's letter, a dash, a short name: "a-circle"
  std::string description;  // one line
  Kind kind = Kind::Conic;
  bool is_polygon = false;
  bool is_convex = false;
  mpq_class semi_x, semi_y;                   // Conic only
  std::vector<RationalPoint> control_points;  // QuadraticSpline only, counterclockwise
  std::vector<RationalPoint> vertices;        // Polygon only, counterclockwise

  char letter() const { return name.empty() ? '?' : name[0]; }

  // How many pieces t is split into evenly: 4 quarter arcs, one segment per
  // control point, one edge per vertex. Piece i covers [i/m, (i+1)/m).
  int pieces() const;

  // True iff t is a polygon vertex (m*t an integer). Never true for curves.
  bool on_vertex(const mpq_class& t) const;

  // p(t) for t in [0, 1) (vertices included). Throws std::domain_error for t
  // outside [0, 1).
  void position(const mpq_class& t, mpq_class& x, mpq_class& y) const;

  // p(t) and the exact inward normal there, scaled as described above.
  // Throws std::domain_error for t outside [0, 1) or on a polygon vertex,
  // where the normal is not defined.
  void point(const mpq_class& t, mpq_class& x, mpq_class& y, mpq_class& nx, mpq_class& ny) const;

  // The limits of p and of the normal as t' -> t from below, for t in (0, 1].
  // At t = 1 this is the end of the boundary, which a closed boundary joins
  // to p(0); at a polygon vertex it is the vertex and the normal of the edge
  // that ends there. Throws std::domain_error for t outside (0, 1].
  void left_limit(const mpq_class& t, mpq_class& x, mpq_class& y, mpq_class& nx,
                  mpq_class& ny) const;
};

// The nine objects, a..i, built once.
const std::vector<TestObject>& test_objects();

// By full name ("a-circle"), letter ("a") or short name ("circle"); nullptr
// if none matches.
const TestObject* find_test_object(std::string_view name);

// t = (bits >> 32) / 2^32, canonical: the top 32 bits of one engine output.
mpq_class t_from_bits(std::uint64_t bits);

struct SampleStats {
  std::uint64_t draws = 0;              // engine outputs used
  std::uint64_t rejected_vertices = 0;  // of which gave a polygon vertex
};

// n parameters t in [0, 1), none a vertex, from std::mt19937_64(seed).
std::vector<mpq_class> sample_parameters(const TestObject& object, int n, std::uint64_t seed,
                                         SampleStats* stats = nullptr);

// As sample_parameters, drawing the 64-bit outputs from `next_bits` (tests
// use it to feed vertex draws on purpose). Throws std::runtime_error after
// 1000 vertex draws in a row, which an honest generator never produces.
std::vector<mpq_class> sample_parameters_from(const TestObject& object, int n,
                                              const std::function<std::uint64_t()>& next_bits,
                                              SampleStats* stats = nullptr);

// The contacts at those parameters: exact point, exact inward normal, and mu
// (the paper uses 1120/6351 and 3/4). Throws std::invalid_argument for n < 0
// or mu <= 0.
std::vector<Contact> sample_contacts(const TestObject& object, int n, std::uint64_t seed,
                                     const mpq_class& mu, SampleStats* stats = nullptr);
std::vector<Contact> contacts_at(const TestObject& object, const std::vector<mpq_class>& ts,
                                 const mpq_class& mu);

// Every grasp (contacts[i], contacts[j], contacts[k]), i < j < k, in
// lexicographic order, contact order i, j, k, no expected verdict. Costly:
// 200 contacts give 1,313,400 grasps, 35 million mpq_class, about 3 GB and
// several seconds to build (and to free); prefer for_each_triple over the
// contacts where that matters.
std::vector<Grasp> all_triples(const std::vector<Contact>& contacts);

// The grasp (contacts[i], contacts[j], contacts[k]); throws std::out_of_range.
Grasp triple_grasp(const std::vector<Contact>& contacts, std::size_t i, std::size_t j, std::size_t k);

// For figures. A closed polyline (the last point joins the first): for a
// polygon its vertices, for a curve p(j/n) for j = 0..n-1, in doubles.
std::vector<std::pair<double, double>> outline(const TestObject& object, int n = 400);

struct Extent {
  double xmin, xmax, ymin, ymax;
  double diameter;  // largest distance between two boundary points
};

// From the vertices (polygons) or from outline(object, 2048) (curves, whose
// inscribed polyline under-estimates by well under 0.01 units).
Extent extent(const TestObject& object);

}  // namespace fc
