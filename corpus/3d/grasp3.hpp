// A spatial three-contact grasp exactly as a `.grasps3` line states it (the
// input contract: docs/input.md, "3D grasps"). Every number is an exact
// rational; kernels never see this type directly but a number-type view made
// from it, which is where rounding to a build's number type happens.
#pragma once

#include <gmpxx.h>

#include <array>
#include <optional>
#include <vector>

namespace fc {

using Vec3Q = std::array<mpq_class, 3>;

struct Contact3 {
  // How the friction cone is given: a circular cone by its inward normal and
  // friction coefficient, {f : |f x n| <= mu (f . n)} (half-angle atan(mu));
  // or a polyhedral cone by its K edge directions (1 <= K <= 64, inside an
  // open half-space; K = 1 is a frictionless contact).
  enum class Form { Circular, Polyhedral };

  Vec3Q p;  // contact point
  Form form = Form::Circular;
  Vec3Q n;                   // Form::Circular: inward normal, any nonzero length
  mpq_class mu;              // Form::Circular: mu > 0
  std::vector<Vec3Q> edges;  // Form::Polyhedral: the cone's edge directions

  static Contact3 circular(Vec3Q p, Vec3Q n, mpq_class mu) {
    Contact3 c;
    c.p = std::move(p);
    c.n = std::move(n);
    c.mu = std::move(mu);
    return c;
  }
  static Contact3 polyhedral(Vec3Q p, std::vector<Vec3Q> edges) {
    Contact3 c;
    c.form = Form::Polyhedral;
    c.p = std::move(p);
    c.edges = std::move(edges);
    return c;
  }
};

struct Grasp3 {
  std::array<Contact3, 3> contacts;
  // The exact verdict a regression corpus line states (its last token).
  std::optional<bool> expected;
};

// Limits of the `.grasps3` polyhedral line kind.
inline constexpr int kMinConeEdges = 1;
inline constexpr int kMaxConeEdges = 64;

}  // namespace fc
