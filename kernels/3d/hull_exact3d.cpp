#include "kernels/3d/hull_exact3d.hpp"

#include <cstddef>
#include <optional>

#include "kernels/3d/cone_sandwich.hpp"
#include "predicates/number_types.hpp"

namespace fc {

namespace {

mpq_class dot(const Vec3Q& a, const Vec3Q& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3Q cross(const Vec3Q& a, const Vec3Q& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3Q minus(const Vec3Q& a, const Vec3Q& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// The normal of the contact plane, (p2 - p1) x (p3 - p1); zero iff the
// contacts are collinear or coincide.
Vec3Q contact_plane_normal(const Grasp3& g) {
  const auto& c = g.contacts;
  return cross(minus(c[1].p, c[0].p), minus(c[2].p, c[0].p));
}

void append_wrenches(std::vector<Wrench6Q>& out, const Vec3Q& p, const std::vector<Vec3Q>& edges) {
  for (const Vec3Q& e : edges) {
    const Vec3Q t = cross(p, e);
    out.push_back({e[0], e[1], e[2], t[0], t[1], t[2]});
  }
}

enum class Side { Inscribed, Circumscribed };

// The wrenches of g with every circular cone replaced by its verified
// pyramid of that side at `facets` edges; nothing if a verification failed.
std::optional<std::vector<Wrench6Q>> pyramid_wrenches(const Grasp3& g, Side side, int facets) {
  std::vector<Wrench6Q> w;
  for (const Contact3& c : g.contacts) {
    if (c.form == Contact3::Form::Polyhedral) {
      append_wrenches(w, c.p, c.edges);
      continue;
    }
    const std::optional<std::vector<Vec3Q>> edges = side == Side::Inscribed
                                                        ? inscribed_pyramid_q(c.n, c.mu, facets)
                                                        : circumscribed_pyramid_q(c.n, c.mu, facets);
    if (!edges) return std::nullopt;
    append_wrenches(w, c.p, *edges);
  }
  return w;
}

bool any_one_sided(const Grasp3& g) {
  for (int i = 0; i < 3; ++i)
    if (one_sided_cone(g, i)) return true;
  return false;
}

Verdict decided(HullExact3Stats* stats, HullExact3Step step, Verdict v, std::size_t level = 0) {
  if (stats) {
    switch (step) {
      case HullExact3Step::Collinear: ++stats->collinear; break;
      case HullExact3Step::PolyhedralLp: ++stats->polyhedral_lp; break;
      case HullExact3Step::OneSided: ++stats->one_sided; break;
      case HullExact3Step::Sandwich: ++stats->sandwich[level]; break;
      case HullExact3Step::Undecided: ++stats->undecided; break;
    }
  }
  return v;
}

}  // namespace

bool contacts_collinear(const Grasp3& g) {
  const Vec3Q m = contact_plane_normal(g);
  return sign(m[0]) == 0 && sign(m[1]) == 0 && sign(m[2]) == 0;
}

// The one-sided argument. Let the contacts be non-collinear, m != 0 the
// normal of their plane. Move the torque origin into the plane (the map
// (f, tau) -> (f, tau - q x f) is invertible and linear, so positive
// spanning does not change), and write f = (f . m^) m^ + f_P with f_P in the
// plane, m^ = m / |m|. For a contact p in the plane,
//   p x f = (f . m^) (p x m^) + p x f_P,
// where p x m^ lies in the plane and p x f_P is along m^. The linear,
// surjective projection Pi(f, tau) = (f . m^, tau minus its m^ part) onto
// R x plane = W_perp therefore sends every wrench of contact i to
// (f . m^) u_i, u_i = (1, p_i x m^). The u_i are a basis of W_perp: p -> p x m^
// is a rotation by 90 degrees in the plane, so the p_i x m^ are three
// non-collinear points and the (1, p_i x m^) are linearly independent.
// If the grasp were force closure, the Pi-images of its wrenches would
// positively span W_perp. But if every f of cone i has f . m >= 0 (or every
// f . m <= 0), the images of contact i lie on the ray of u_i (or of -u_i),
// the others on the lines of u_j, u_k, and their conic hull
// {a u_i + b u_j + c u_k : a >= 0} (resp. a <= 0) misses -u_i (resp. u_i).
// So a single one-sided cone rules force closure out.
//
// Exact tests. Polyhedral: every edge has e . m >= 0, or every e . m <= 0.
// Circular: over the cone's section n + t (t . n = 0, |t| <= mu |n|),
// (n + t) . m is smallest at n . m - mu |n| |m_perp| with |m_perp| =
// |n x m| / |n| (m_perp the part of m orthogonal to n), so every f . m >= 0
// iff n . m >= mu |n x m|, and every f . m <= 0 iff -n . m >= mu |n x m|;
// together: n . m != 0 and (n . m)^2 >= mu^2 |n x m|^2 (when n . m = 0,
// n x m != 0 and neither holds).
bool one_sided_cone(const Grasp3& g, int i) {
  const Vec3Q m = contact_plane_normal(g);
  const Contact3& c = g.contacts[static_cast<std::size_t>(i)];
  if (c.form == Contact3::Form::Polyhedral) {
    bool nonnegative = true, nonpositive = true;
    for (const Vec3Q& e : c.edges) {
      const int s = sign(dot(e, m));
      nonnegative = nonnegative && s >= 0;
      nonpositive = nonpositive && s <= 0;
    }
    return nonnegative || nonpositive;
  }
  const mpq_class nm = dot(c.n, m);
  if (sign(nm) == 0) return false;
  const Vec3Q nxm = cross(c.n, m);
  return sign(nm * nm - c.mu * c.mu * dot(nxm, nxm)) >= 0;
}

std::vector<Wrench6Q> polyhedral_wrenches6(const Grasp3& g) {
  std::vector<Wrench6Q> w;
  for (const Contact3& c : g.contacts)
    if (c.form == Contact3::Form::Polyhedral) append_wrenches(w, c.p, c.edges);
  return w;
}

Verdict hull_exact3d(const Grasp3& g, HullExact3Stats* stats) { return hull_exact3d(g, HullExact3Options{}, stats); }

Verdict hull_exact3d(const Grasp3& g, const HullExact3Options& options, HullExact3Stats* stats) {
  if (stats) ++stats->grasps;
  if (contacts_collinear(g)) return decided(stats, HullExact3Step::Collinear, Verdict::NotForceClosure);

  bool all_polyhedral = true;
  for (const Contact3& c : g.contacts) all_polyhedral = all_polyhedral && c.form == Contact3::Form::Polyhedral;
  if (all_polyhedral)
    return decided(stats, HullExact3Step::PolyhedralLp, verdict(positively_spans_r6(polyhedral_wrenches6(g))));

  if (options.one_sided_first && any_one_sided(g))
    return decided(stats, HullExact3Step::OneSided, Verdict::NotForceClosure);

  for (std::size_t level = 0; level < kSandwichFacets.size(); ++level) {
    const int facets = kSandwichFacets[level];
    if (facets > options.max_facets) break;
    const std::optional<std::vector<Wrench6Q>> inner = pyramid_wrenches(g, Side::Inscribed, facets);
    if (!inner && stats) ++stats->unverified_pyramids;
    if (inner && positively_spans_r6(*inner))
      return decided(stats, HullExact3Step::Sandwich, Verdict::ForceClosure, level);
    const std::optional<std::vector<Wrench6Q>> outer = pyramid_wrenches(g, Side::Circumscribed, facets);
    if (!outer && stats) ++stats->unverified_pyramids;
    if (outer && !positively_spans_r6(*outer))
      return decided(stats, HullExact3Step::Sandwich, Verdict::NotForceClosure, level);
  }

  if (!options.one_sided_first && any_one_sided(g))
    return decided(stats, HullExact3Step::OneSided, Verdict::NotForceClosure);
  return decided(stats, HullExact3Step::Undecided, Verdict::Undecided);
}

}  // namespace fc
