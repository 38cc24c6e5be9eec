// The reduction of a spatial three-contact grasp to a planar one (the
// paper's Sec. 5, Prop. 5 of Li et al.), with the cases where a cone only
// touches the contact plane decided from the definition of force closure.
//
// Setting. Contacts p_1, p_2, p_3, cones C_i, wrench cone K = sum of the
// cones {(f, p_i x f) : f in C_i}; force closure (FC) iff K = R^6.
// Changing the torque's reference point to p_1, (f, t) -> (f, t - p_1 x f),
// is a linear automorphism of R^6, so we may take p_1 = 0.
//
// Collinear contacts (coincident ones included) are never FC: with all p_i
// on a line through 0 with direction d, every wrench (f, p_i x f) has torque
// orthogonal to d, so K misses (0, d).
//
// Otherwise let m = (p_2 - p_1) x (p_3 - p_1) != 0, P the plane of the
// contacts, and split R^6 = W_P + W_perp with
//   W_P    = {(f, t) : f.m = 0, t parallel to m}   (planar wrenches),
//   W_perp = {(f, t) : f parallel to m, t.m = 0}.
// A force f at p_i in P is f_P + (f.m^) m^ (m^ = m/|m|, f_P in P), and its
// wrench is (f_P, p_i x f_P) + (f.m^) c_i with (f_P, p_i x f_P) in W_P and
// c_i = (m^, p_i x m^) in W_perp. c_1, c_2, c_3 are a basis of W_perp
// exactly when the contacts are not collinear. Let pi be the projection onto
// W_perp along W_P: pi(K) = {sum_i t_i c_i : t_i in T_i}, T_i = {f.m^ : f in C_i}.
//
// (a) Necessary: if K = R^6 then pi(K) = W_perp, so every T_i contains both
//     signs: every cone has forces strictly on both sides of P. A cone that
//     misses P, is tangent to it, touches it in an edge or a face, lies on
//     one side, or a frictionless contact (one edge) therefore makes the
//     grasp NOT FC, whatever the other contacts are.
// (b) If every cone crosses P: K = R^6 iff the planar grasp of the slices
//     S_i = C_i ∩ P is planar FC (its wrenches positively span W_P).
//     =>: take w in W_P; w = sum_i (F_i, p_i x F_i) with F_i in C_i (the sum
//     of the forces at contact i; C_i is a convex cone). Then
//     0 = pi(w) = sum_i (F_i.m^) c_i, so every F_i.m = 0, F_i in S_i, and w
//     is a wrench of the planar grasp of the slices.
//     <=: K contains the subspace W_P (planar FC) and pi(K) = W_perp (each
//     T_i is all of R, each cone crossing P). For any w, pick k in K with
//     pi(k) = pi(w); then w - k is in W_P, which is in K, so w = k + (w - k)
//     is in K.
//
// Planar coordinates. u = p_2 - p_1, v = m x u, so u x v = |u|^2 m and
// (u, v, m) is right-handed. A position q in P maps to ((q-p_1).u, (q-p_1).v)
// and an in-plane force f to (f.u, f.v): the same invertible linear map A on
// P for both (no normalisation, no division). A planar wrench (f, t m^) maps
// to (A f, det(A) t) with det A = |u|^2 |m| > 0 in an orthonormal frame of
// P oriented by m, an invertible linear map of the planar wrench space, so
// planar FC is preserved, and so are counterclockwise (about m) and left/
// right: the planar kernels (kernels/cone_grasp.hpp) take the left edge to
// be the counterclockwise one, as cone_slice.hpp labels them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "kernels/3d/cone_slice.hpp"
#include "kernels/3d/grasp3_view.hpp"
#include "kernels/cone_grasp.hpp"
#include "predicates/core_expr.hpp"
#include "predicates/square_root.hpp"

namespace fc {

// Which case of the reduction decided the grasp (for tests and statistics).
enum class Reduction3Case : std::uint8_t {
  CollinearContacts,   // no contact plane: not force closure
  ConeMissesPlane,     // some slice is empty: (a), not force closure
  ConeTangentToPlane,  // some circular cone is tangent to P: (a), not force closure
  ConeTouchesPlane,    // some polyhedral cone on one closed side of P: (a), not force closure
  Planar,              // every cone crosses P: (b), the planar test decides
};

// The case a contact whose cone does not cross P puts the grasp in.
inline Reduction3Case case_of(SliceKind k) {
  switch (k) {
    case SliceKind::NotSliced: return Reduction3Case::CollinearContacts;
    case SliceKind::CircularEmpty:
    case SliceKind::PolyhedralEmpty: return Reduction3Case::ConeMissesPlane;
    case SliceKind::CircularTangent: return Reduction3Case::ConeTangentToPlane;
    case SliceKind::Frictionless:
    case SliceKind::PolyhedralEdge:
    case SliceKind::PolyhedralFace: return Reduction3Case::ConeTouchesPlane;
    default: return Reduction3Case::Planar;
  }
}

// One slice in planar coordinates. Rational edges: left (lx, ly), right
// (rx, ry). CircularWedge: the edges are (lx, ly) ± sqrt(disc) (rx, ry).
template <class NT>
struct PlanarSlice {
  SliceKind kind = SliceKind::NotSliced;
  NT x, y;
  NT lx, ly, rx, ry;
  NT disc;
  bool with_root() const { return kind == SliceKind::CircularWedge; }
};

template <class NT>
struct Reduction3 {
  Reduction3Case kase = Reduction3Case::CollinearContacts;
  std::array<SliceKind, 3> kinds{SliceKind::NotSliced, SliceKind::NotSliced, SliceKind::NotSliced};
  // Only for the Planar case (left empty otherwise: nothing is built for a
  // grasp that the necessary condition already decides).
  std::optional<std::array<PlanarSlice<NT>, 3>> slices;
  bool needs_roots() const {
    return kinds[0] == SliceKind::CircularWedge || kinds[1] == SliceKind::CircularWedge ||
           kinds[2] == SliceKind::CircularWedge;
  }
};

// How much reduce3 computes: the kernels stop at the first contact whose
// cone does not cross P (the verdict is then known); tests and statistics
// ask for every contact's slice kind.
enum class Reduction3Scope : std::uint8_t { FirstFailure, AllContacts };

// The case is that of the first contact whose cone does not cross P (the
// verdict does not depend on which one names it). Planar coordinates are
// computed only when every cone crosses P.
template <class NT>
Reduction3<NT> reduce3(const Grasp3View<NT>& g, Reduction3Scope scope = Reduction3Scope::AllContacts) {
  Reduction3<NT> out;
  const Vector3<NT> u = g.c[1].p - g.c[0].p;
  const Vector3<NT> w = g.c[2].p - g.c[0].p;
  const Vector3<NT> m = u.cross(w);
  if (sign(m[0]) == 0 && sign(m[1]) == 0 && sign(m[2]) == 0) return out;
  const NT mm = m.dot(m);

  out.kase = Reduction3Case::Planar;
  std::array<CircularTerms<NT>, 3> terms;
  std::array<std::optional<ConeSlice3<NT>>, 3> polyhedral;
  for (int i = 0; i < 3; ++i) {
    const Contact3View<NT>& c = g.c[i];
    if (c.form == Contact3::Form::Circular) {
      out.kinds[i] = circular_slice_kind(c.n, c.mu, m, mm, terms[i]);
    } else {
      polyhedral[i] = polyhedral_slice(c.edges, m);
      out.kinds[i] = polyhedral[i]->kind;
    }
    if (!crosses_plane(out.kinds[i]) && out.kase == Reduction3Case::Planar) {
      out.kase = case_of(out.kinds[i]);
      if (scope == Reduction3Scope::FirstFailure) return out;
    }
  }
  if (out.kase != Reduction3Case::Planar) return out;

  const Vector3<NT> v = m.cross(u);
  auto& planar = out.slices.emplace();
  planar[0].x = NT(0);
  planar[0].y = NT(0);
  planar[1].x = u.dot(u);
  planar[1].y = NT(0);  // v is orthogonal to u
  planar[2].x = w.dot(u);
  planar[2].y = w.dot(v);
  for (int i = 0; i < 3; ++i) {
    const ConeSlice3<NT> s = polyhedral[i] ? *polyhedral[i] : circular_wedge(g.c[i].n, m, mm, terms[i]);
    PlanarSlice<NT>& p = planar[i];
    p.kind = s.kind;
    p.lx = s.left.dot(u);
    p.ly = s.left.dot(v);
    p.rx = s.right.dot(u);
    p.ry = s.right.dot(v);
    if (s.with_root()) p.disc = s.disc;
  }
  return out;
}

// A number of the reduction as a number of the planar stage:
//   Rational -> CORE::Expr where a root enters (exactly);
//   SemiStaticDouble -> BoundedDouble, the filtered policy's hand-over: a
//     semi-static value v of magnitude M is within kGamma M of the exact
//     value (every reduction quantity is a polynomial of degree <= 10 with
//     chains of at most 13 operations, within the 32 kGamma budgets), which is
//     a certified enclosure, so the roots and the planar test continue in
//     BoundedDouble;
//   otherwise the same type.
template <class RT, class NT>
RT lift(const NT& x) {
  if constexpr (std::is_same<RT, NT>::value) {
    return x;
  } else if constexpr (std::is_same<NT, SemiStaticDouble>::value && std::is_same<RT, BoundedDouble>::value) {
    return BoundedDouble(x.value(), SemiStaticDouble::kGamma * x.magnitude());
  } else {
    return from_rational<RT>(x);
  }
}

// The number type of the planar stage after a reduction in NT (exact
// rationals: see planar_grasp's callers for the CORE::Expr switch).
template <class NT>
struct planar_number {
  using type = NT;
};
template <>
struct planar_number<SemiStaticDouble> {
  using type = BoundedDouble;  // semi-static has no root, no division
};

// The planar grasp of the slices of a Planar reduction, in number type RT
// (not Rational if some slice has a root).
template <class RT, class NT>
ConeGrasp<RT> planar_grasp(const Reduction3<NT>& red) {
  ConeGrasp<RT> out;
  for (int i = 0; i < 3; ++i) {
    const PlanarSlice<NT>& s = (*red.slices)[i];
    ConeContact<RT>& c = out.c[i];
    c.x = lift<RT>(s.x);
    c.y = lift<RT>(s.y);
    if (s.with_root()) {
      if constexpr (std::is_same<RT, Rational>::value) {
        // Rationals have no roots: the exact path uses CORE::Expr for these.
        throw std::logic_error("planar_grasp<Rational> of a slice with a square root");
      } else {
        const RT ax = lift<RT>(s.lx), ay = lift<RT>(s.ly), bx = lift<RT>(s.rx), by = lift<RT>(s.ry);
        const RT root = square_root(lift<RT>(s.disc));
        c.lx = ax + root * bx;
        c.ly = ay + root * by;
        c.rx = ax - root * bx;
        c.ry = ay - root * by;
      }
    } else {
      c.lx = lift<RT>(s.lx);
      c.ly = lift<RT>(s.ly);
      c.rx = lift<RT>(s.rx);
      c.ry = lift<RT>(s.ry);
    }
  }
  return out;
}

}  // namespace fc
