// Rational pyramids sandwiching a circular friction cone
// C = {f : |f x n| <= mu (f . n)}, for the exact 3D reference
// (kernels/3d/hull_exact3d.hpp): an inscribed pyramid P (P inside C) and a
// circumscribed one Q (C inside Q). The wrench map f -> (f, p x f) is
// linear, so the wrench cone of P is inside that of C, which is inside that
// of Q; hence a grasp whose circular cones are replaced by their P's and is
// force closure is force closure, and one whose cones are replaced by their
// Q's and is not, is not.
//
// The edges are placed from double approximations (the pyramid of
// kernels/3d/wrenches6.hpp with a shrunk or grown friction coefficient,
// a safety margin between the pyramid and the cone's boundary), read back as
// the exact dyadic rationals those doubles are (first rounded to a grid
// 2^12 times finer than the margin, for smaller numbers in the exact LP; at
// full double precision if that fails its check), and then VERIFIED in exact
// rational arithmetic: the containment claims rest on the verification
// alone, never on the doubles. A pyramid that fails its verification (a
// double overflow, a mu too small for the margin to survive rounding, ...)
// is not returned, and the caller cannot use that side at that level.
//
// Inscribed, verified edge by edge: e . n > 0 and |e x n|^2 <= mu^2 (e . n)^2,
// i.e. e is in C; C is convex, so the conic hull of the edges is inside C.
//
// Circumscribed, verified in the cross-section plane H = {f : f . n = |n|^2},
// where C is the disc D of centre n (the axis point) and radius r = mu |n|
// (f = n + t with t . n = 0 has |f x n| = |t| |n|, so |f x n| <= mu f . n
// reads |t| <= mu |n|). Each edge must have e . n > 0; it meets H at
// v_k = e_k |n|^2 / (e_k . n) = n + t_k, t_k . n = 0 (exact rationals). Checked,
// for every consecutive pair (cyclically):
//   (i)  (t_k x t_k+1) . n > 0: the turn from t_k to t_k+1 about n is
//        counter-clockwise by an angle strictly between 0 and pi;
//   (ii) |t_k x t_k+1|^2 >= r^2 |t_k+1 - t_k|^2: the line through v_k and v_k+1
//        is at distance >= r from the centre (that distance is
//        |t_k x t_k+1| / |t_k+1 - t_k|).
// Claim: then D is inside conv(v_1..v_K), so C is inside the cone of the
// edges (every nonzero f of C has f . n > 0, and f |n|^2 / (f . n) is in D;
// f = 0 is in every cone). Proof. By (i) the angles phi_k from t_k to t_k+1
// are in (0, pi) and sum to 2 pi w for an integer w >= 1 (the walk returns to
// t_1), so the closed sectors between t_k and t_k+1 cover every direction.
// (1) 0 is in conv(t_1..t_K): otherwise all t_k lie in an open half-plane,
// their directions in an open arc shorter than pi, and a counter-clockwise
// step of less than pi between two directions of that arc stays in it and
// increases the angle measured along it, so the walk could never return to
// t_1. (2) Let x = n + t be in D, t != 0. t lies in some sector:
// t = a t_k + b t_k+1 with a, b >= 0 (the sector's angle is below pi). If
// a + b > 1, t is strictly beyond the line through t_k, t_k+1, so
// |t| > (distance of that line from 0) >= r >= |t| by (ii): impossible. So
// t = a t_k + b t_k+1 + (1 - a - b) 0 is in conv(0, t_k, t_k+1), which by (1)
// is inside conv(t_1..t_K). Adding n: x is in conv(v_1..v_K).
#pragma once

#include <gmpxx.h>

#include <optional>
#include <vector>

#include "corpus/3d/grasp3.hpp"

namespace fc {

// The margins used at `facets` edges: the inscribed pyramid sits on the
// cone of friction mu (1 - delta), the circumscribed one's polygon has its
// vertices at radius mu (1 + delta) / cos(pi / facets) (so its edges are at
// mu (1 + delta)), with delta = (1 - cos(pi / facets)) / 8: a fixed fraction
// of the gap the polygon itself leaves, so refining shrinks both.
double sandwich_margin(int facets);

// Exact membership: e . n > 0 and |e x n|^2 <= mu^2 (e . n)^2.
bool in_circular_cone(const Vec3Q& e, const Vec3Q& n, const mpq_class& mu);

// The circumscription check (i), (ii) above, for edges in cyclic order.
bool surrounds_circular_cone(const std::vector<Vec3Q>& edges, const Vec3Q& n, const mpq_class& mu);

// The verified pyramids of `facets` >= 3 edges, or nothing.
std::optional<std::vector<Vec3Q>> inscribed_pyramid_q(const Vec3Q& n, const mpq_class& mu, int facets);
std::optional<std::vector<Vec3Q>> circumscribed_pyramid_q(const Vec3Q& n, const mpq_class& mu, int facets);

}  // namespace fc
