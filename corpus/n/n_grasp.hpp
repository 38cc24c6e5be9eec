// A planar grasp of any number of contacts, exactly as a corpus file states
// it (docs/input.md, "N planar contacts"). Each contact is a corpus Contact;
// an `n` line gives every contact in normal form with its own mu >= 0, and
// mu = 0 is a frictionless contact: one wrench, along its normal. A
// three-contact grasp of any line kind converts losslessly (n_grasp_of), so
// the N-contact kernels run on every planar corpus.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "corpus/grasp.hpp"

namespace fc {

// The range of N an `n` line may state.
inline constexpr std::size_t kMinContactsN = 1;
inline constexpr std::size_t kMaxContactsN = 100000;

struct NGrasp {
  std::vector<Contact> contacts;
  std::optional<bool> expected;  // the exact verdict a regression line states
};

// Normal form with mu == 0: a single wrench along the normal (no cone).
inline bool frictionless(const Contact& c) { return c.form == Contact::Form::Normal && sgn(c.mu) == 0; }

inline NGrasp n_grasp_of(const Grasp& g) {
  NGrasp n;
  if (g.many) return *g.many;
  n.contacts.assign(g.contacts.begin(), g.contacts.end());
  n.expected = g.expected;
  return n;
}

}  // namespace fc
