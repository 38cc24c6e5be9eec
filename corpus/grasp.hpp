// A planar three-contact grasp exactly as a corpus file states it. Every
// number is an exact rational (docs/input.md, "Planar grasps"); kernels
// never see this type directly but a ConeGrasp<NT> made from it
// (kernels/cone_grasp.hpp), which is where rounding to a number type happens.
#pragma once

#include <gmpxx.h>

#include <array>
#include <memory>
#include <optional>

namespace fc {

struct NGrasp;  // corpus/n/n_grasp.hpp

struct Contact {
  // How the friction cone is given: by an inward normal and a friction
  // coefficient (cone edges n ± mu*rot90(n)), or by its two edge directions
  // directly, as the 3D reduction produces them.
  enum class Form { Normal, Cone };

  mpq_class x, y;  // contact point
  Form form = Form::Normal;
  mpq_class nx, ny, mu;      // Form::Normal: inward normal (any nonzero length), mu > 0
  mpq_class lx, ly, rx, ry;  // Form::Cone: left and right edge directions

  static Contact with_normal(mpq_class x, mpq_class y, mpq_class nx, mpq_class ny, mpq_class mu) {
    Contact c;
    c.x = std::move(x); c.y = std::move(y);
    c.nx = std::move(nx); c.ny = std::move(ny); c.mu = std::move(mu);
    return c;
  }
  static Contact with_cone(mpq_class x, mpq_class y, mpq_class lx, mpq_class ly, mpq_class rx, mpq_class ry) {
    Contact c;
    c.form = Form::Cone;
    c.x = std::move(x); c.y = std::move(y);
    c.lx = std::move(lx); c.ly = std::move(ly); c.rx = std::move(rx); c.ry = std::move(ry);
    return c;
  }
};

struct Grasp {
  std::array<Contact, 3> contacts;
  // The exact verdict a regression corpus line states (its 14th token).
  std::optional<bool> expected;
  // Set for an `n` line (any number of contacts, corpus/n/n_grasp.hpp): the
  // grasp is *many and `contacts` above is unused. Three-contact kernels
  // refuse such a grasp; the N-contact ones (kernels/n/) take both kinds.
  std::shared_ptr<const NGrasp> many;
};

}  // namespace fc
