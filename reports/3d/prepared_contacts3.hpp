// One contact set of the 3D study converted once into every form its loops
// need: the exact contacts (for exact fallbacks and references), and their
// views in double (the double build), SemiStaticDouble (the filtered
// policy's first stage for triples) and BoundedDouble (its stage for pairs).
// Triples are then assembled from these per contact, never converted again.
#pragma once

#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/grasp3_view.hpp"
#include "predicates/number_types.hpp"

namespace fc {

struct PreparedContacts3 {
  std::vector<Contact3> exact;
  std::vector<Contact3View<double>> as_double;
  std::vector<Contact3View<SemiStaticDouble>> as_filter;
  std::vector<Contact3View<BoundedDouble>> as_bounded;

  explicit PreparedContacts3(std::vector<Contact3> contacts) : exact(std::move(contacts)) {
    for (const Contact3& c : exact) {
      as_double.push_back(to_contact3_view<double>(c));
      as_filter.push_back(to_contact3_view<SemiStaticDouble>(c));
      as_bounded.push_back(to_contact3_view<BoundedDouble>(c));
    }
  }
  std::size_t size() const { return exact.size(); }
  Grasp3 grasp(std::size_t i, std::size_t j, std::size_t k) const {
    Grasp3 g;
    g.contacts = {exact[i], exact[j], exact[k]};
    return g;
  }
};

}  // namespace fc
