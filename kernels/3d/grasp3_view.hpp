// A spatial grasp as the 3D kernels see it: every input number of the exact
// Grasp3 rounded to the number type NT of the build (from_rational<NT>), the
// vectors as Eigen::Matrix<NT, 3, 1>. This conversion is the only place where
// the input is rounded; everything after it is the build's own arithmetic.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "predicates/eigen_traits.hpp"
#include "predicates/number_types.hpp"

namespace fc {

template <class NT>
using Vector3 = Eigen::Matrix<NT, 3, 1>;

template <class NT>
struct Contact3View {
  Contact3::Form form = Contact3::Form::Circular;
  Vector3<NT> p;
  Vector3<NT> n;                   // Form::Circular
  NT mu;                           // Form::Circular
  std::vector<Vector3<NT>> edges;  // Form::Polyhedral
};

template <class NT>
struct Grasp3View {
  std::array<Contact3View<NT>, 3> c;
};

template <class NT>
Vector3<NT> to_vector3(const Vec3Q& v) {
  return Vector3<NT>(from_rational<NT>(v[0]), from_rational<NT>(v[1]), from_rational<NT>(v[2]));
}

template <class NT>
Contact3View<NT> to_contact3_view(const Contact3& in) {
  Contact3View<NT> out;
  out.form = in.form;
  out.p = to_vector3<NT>(in.p);
  if (in.form == Contact3::Form::Circular) {
    out.n = to_vector3<NT>(in.n);
    out.mu = from_rational<NT>(in.mu);
  } else {
    out.edges.reserve(in.edges.size());
    for (const Vec3Q& e : in.edges) out.edges.push_back(to_vector3<NT>(e));
  }
  return out;
}

template <class NT>
Grasp3View<NT> to_grasp3_view(const Grasp3& g) {
  Grasp3View<NT> out;
  for (int i = 0; i < 3; ++i) out.c[i] = to_contact3_view<NT>(g.contacts[i]);
  return out;
}

}  // namespace fc
