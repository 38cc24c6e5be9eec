#include "kernels/registry.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "kernels/bm/bm.hpp"
#include "kernels/ccd/ccd.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/hull_exact.hpp"
#include "kernels/liu/liu.hpp"
#include "kernels/n/registry_n.hpp"
#include "kernels/llc/llc.hpp"
#include "kernels/ns/ns.hpp"
#include "kernels/qhull.hpp"
#include "kernels/registry_entries.hpp"
#include "kernels/span/positive_span3.hpp"
#include "kernels/zc/zc.hpp"
#include "kernels/zw/zw.hpp"

namespace fc {

using Kind = PrecisionChoice::Kind;

std::string PrecisionChoice::name() const {
  switch (kind) {
    case Kind::Double: return "double";
    case Kind::Interval: return "interval";
    case Kind::Exact: return "exact";
    case Kind::Filtered: return "filtered";
    case Kind::Mpfr: return "mpfr:" + std::to_string(bits);
  }
  return "?";
}

std::optional<PrecisionChoice> parse_precision(std::string_view text, std::string* why) {
  PrecisionChoice p;
  if (text == "double") { p.kind = Kind::Double; return p; }
  if (text == "interval") { p.kind = Kind::Interval; return p; }
  if (text == "exact") { p.kind = Kind::Exact; return p; }
  if (text == "filtered") { p.kind = Kind::Filtered; return p; }
  if (text.substr(0, 5) == "mpfr:") {
    std::string_view digits = text.substr(5);
    int bits = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), bits);
    if (ec == std::errc() && end == digits.data() + digits.size() && bits >= 2 && bits <= 100000) {
      p.kind = Kind::Mpfr;
      p.bits = bits;
      return p;
    }
    if (why) *why = "mpfr precision must be an integer number of bits from 2 to 100000, got '" +
                    std::string(digits) + "'";
    return std::nullopt;
  }
  if (why) *why = "unknown precision '" + std::string(text) +
                  "' (choose double, interval, exact, filtered or mpfr:BITS)";
  return std::nullopt;
}

namespace {

using Runner = std::function<Verdict(const Grasp&, ClassifyStats&)>;

// A kernel templated over the number type, run under the chosen policy.
template <class Kernel>
Runner bind_policy(const PrecisionChoice& p, Kernel kernel = Kernel{}) {
  switch (p.kind) {
    case Kind::Double:
      return [kernel](const Grasp& g, ClassifyStats&) { return evaluate<precision::Double>(kernel, g); };
    case Kind::Interval:
      return [kernel](const Grasp& g, ClassifyStats&) { return evaluate<precision::Interval>(kernel, g); };
    case Kind::Exact:
      return [kernel](const Grasp& g, ClassifyStats&) { return evaluate<precision::Exact>(kernel, g); };
    case Kind::Filtered:
      return [kernel](const Grasp& g, ClassifyStats& s) { return evaluate<precision::Filtered>(kernel, g, &s.filter); };
    case Kind::Mpfr: {
      const int bits = p.bits;
      return [kernel, bits](const Grasp& g, ClassifyStats&) {
        MpfrNumber<0>::set_precision(bits);  // per call: the classifier may move between threads
        return evaluate<precision::Mpfr<0>>(kernel, g);
      };
    }
  }
  throw std::logic_error("unhandled precision");
}

// A kernel that runs in double only (a library, a tolerance, a square root).
template <class Fn>
Runner bind_double(Fn fn) {
  return [fn](const Grasp& g, ClassifyStats&) { return verdict(fn(to_cone_grasp<double>(g))); };
}

template <class Kernel>
bool run_double(const ConeGrasp<double>& g) {
  return Kernel{}(g);
}
bool run_qhull(const ConeGrasp<double>& g) { return qhull_force_closure(g).force_closure; }
bool run_zc(const ConeGrasp<double>& g) { return zc_force_closure(g); }
bool run_ccd(const ConeGrasp<double>& g) { return ccd_force_closure(g); }
bool run_liu(const ConeGrasp<double>& g) { return liu_force_closure(g); }
bool run_zw(const ConeGrasp<double>& g) { return zw_force_closure(g); }

static_assert(KernelOptions{}.zc_epsilon == ZC_DEFAULT_EPSILON, "one default for zc's epsilon");

const std::vector<Kind> kAllPrecisions = {Kind::Double, Kind::Interval, Kind::Exact, Kind::Filtered};
const std::vector<Kind> kDoubleOnly = {Kind::Double};
// A reference: no double build, so the paper study and the bench tables,
// which time every double build, stay the paper's.
const std::vector<Kind> kCertifiedOnly = {Kind::Interval, Kind::Exact, Kind::Filtered};

// One entry a kernel: what `fcstudy kernels` says of it, and how to run it.
struct Entry {
  KernelInfo info;
  std::function<Runner(const PrecisionChoice&, const KernelOptions&)> bind;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {{"ns", "NS: force-dual plane, four-point hull and segment test, with divisions and flags",
        "Paper Sec. 3 (Algorithms 1-2), the paper's own implementation", kAllPrecisions, true, "",
        run_double<NsKernel>},
       [](const PrecisionChoice& p, const KernelOptions&) { return bind_policy<NsKernel>(p); }},
      {{"ns-hom", "NS division-free: homogeneous dual points, every sign a polynomial's",
        "Paper Sec. 3, homogeneous variant (ours; the README, Kernels)", kAllPrecisions, true, "",
        run_double<NsHomogeneousKernel>},
       [](const PrecisionChoice& p, const KernelOptions&) { return bind_policy<NsHomogeneousKernel>(p); }},
      {{"bm", "Brost-Mason, straightforward: 12 dual points, two Graham-scan hulls, interiors intersected",
        "Paper Sec. 4.1.1 (Brost and Mason 1989)", kAllPrecisions, true, "", run_double<BmKernel>},
       [](const PrecisionChoice& p, const KernelOptions&) { return bind_policy<BmKernel>(p); }},
      {{"llc", "Li-Liu-Cai disposition: trim the cones, then a boundary crossing inside the third cone",
        "Paper Sec. 4.1.2 (Li, Liu, Cai, IEEE TRA 2003), as the paper summarises it", kAllPrecisions, true,
        "incomplete: reports force closure when no cone can be trimmed (Fig. 7b), also in exact arithmetic; "
        "coincident contacts and boundary lines in special position",
        run_double<LlcKernel>},
       [](const PrecisionChoice& p, const KernelOptions&) { return bind_policy<LlcKernel>(p); }},
      {{"gjk", "GJK separating-axis binary query: is the origin in the hull of the six wrenches?",
        "Paper Sec. 4.1.3 (van den Bergen's GJK)", kAllPrecisions, true,
        "cannot tell boundary from interior: an origin on the hull's boundary counts as force closure",
        run_double<GjkKernel>},
       [](const PrecisionChoice& p, const KernelOptions&) { return bind_policy<GjkKernel>(p); }},
      {{"liu", "Liu's ray shooting: ray from an interior point to the origin, exit point by LP (GLPK)",
        "Paper Sec. 4.1.4 (Liu, IEEE TRA 1999)", kDoubleOnly, false,
        "no rank check: co-punctual contacts (a flat hull through the origin) are called force closure; "
        "t* within 1e-9 of 1 is not force closure",
        run_liu},
       [](const PrecisionChoice&, const KernelOptions&) { return bind_double(run_liu); }},
      {{"zc", "Zheng-Chew numerical ray shooting: iterative point-to-hull distances, tolerance epsilon",
        "Paper Sec. 4.1.5 (Zheng and Chew, ICRA 2009)", kDoubleOnly, false,
        "a tolerance: errs once epsilon is large (paper: above 7e-3); boundary grasps count as force closure",
        run_zc},
       [](const PrecisionChoice&, const KernelOptions& o) {
         const double eps = o.zc_epsilon;
         return bind_double([eps](const ConeGrasp<double>& g) { return zc_force_closure(g, eps); });
       }},
      {{"zw", "Zhu-Wang Q distance with a regular-tetrahedron ruler: Q+ and Q- as LPs (GLPK)",
        "Paper Sec. 4.1.6 (Zhu and Wang, IEEE TRA 2003)", kDoubleOnly, false,
        "an origin within 1e-12 (relative) of the hull's boundary is not force closure", run_zw},
       [](const PrecisionChoice&, const KernelOptions&) { return bind_double(run_zw); }},
      {{"hull-exact", "Exact reference: 3D convex hull of the six wrenches, origin strictly inside",
        "Paper Sec. 4.1.7 (CGAL convex_hull_3 over exact rationals)", {Kind::Exact}, false, "", nullptr},
       [](const PrecisionChoice&, const KernelOptions&) -> Runner {
         return [](const Grasp& g, ClassifyStats&) { return verdict(hull_exact_force_closure(g)); };
       }},
      {{"span", "Positive span: signs of 3x3 determinants of wrench triples, no pair one-sided, rank 3",
        "Farkas/Minkowski on the six wrenches (ours; kernels/span/positive_span3.hpp); the fast fuzz reference",
        kCertifiedOnly, false, "", nullptr},
       [](const PrecisionChoice& p, const KernelOptions&) { return bind_policy<SpanKernel>(p); }},
      {{"qhull", "libqhull_r hull of the six wrenches, origin inside every facet (GraspIt's check)",
        "Barber et al., Qhull; as used by GraspIt (options Pp n Qx C-0.0001)", kDoubleOnly, false,
        "a Qhull precision error is reported as not force closure (counted in --stats); boundary grasps "
        "depend on rounding",
        run_qhull},
       [](const PrecisionChoice&, const KernelOptions&) -> Runner {
         return [](const Grasp& g, ClassifyStats& s) {
           const QhullResult r = qhull_force_closure(to_cone_grasp<double>(g));
           s.library_precision_errors += r.precision_error;
           return verdict(r.force_closure);
         };
       }},
      {{"ccd", "libccd's GJK (as in FCL): origin against the wrench hull through a support function",
        "libccd 2.1 (Fiser), ccdGJKIntersect", kDoubleOnly, false,
        "absolute tolerances; cannot tell boundary from interior",
        run_ccd},
       [](const PrecisionChoice&, const KernelOptions&) { return bind_double(run_ccd); }},
  };
  return table;
}


}  // namespace

const std::vector<KernelInfo>& kernel_catalog() {
  static const std::vector<KernelInfo> catalog = infos_of(entries());
  return catalog;
}

const KernelInfo* find_in(const std::vector<KernelInfo>& catalog, std::string_view name) {
  for (const KernelInfo& k : catalog)
    if (k.name == name) return &k;
  return nullptr;
}

const KernelInfo* find_kernel(std::string_view name) { return find_in(kernel_catalog(), name); }

std::string names_of(const std::vector<KernelInfo>& catalog) {
  std::string names;
  for (const KernelInfo& k : catalog) names += (names.empty() ? "" : ", ") + k.name;
  return names;
}

std::string kernel_names() { return names_of(kernel_catalog()); }

const KernelInfo& checked_kernel(const std::vector<KernelInfo>& catalog, std::string_view name,
                                 const PrecisionChoice& precision, const char* what) {
  const KernelInfo* k = find_in(catalog, name);
  if (!k)
    throw std::invalid_argument(std::string("unknown ") + what + " '" + std::string(name) +
                                "' (known: " + names_of(catalog) + ")");
  if (!runs_in(*k, precision.kind))
    throw std::invalid_argument("kernel '" + k->name + "' does not run in precision '" + precision.name() +
                                "' (it supports: " + precision_list(*k) + ")");
  return *k;
}

bool runs_in(const KernelInfo& k, Kind kind) {
  if (kind == Kind::Mpfr) return k.any_mpfr;
  return std::find(k.precisions.begin(), k.precisions.end(), kind) != k.precisions.end();
}

std::string precision_list(const KernelInfo& k) {
  std::string out;
  for (Kind kind : k.precisions) {
    if (!out.empty()) out += ", ";
    PrecisionChoice p;
    p.kind = kind;
    out += p.name();
  }
  if (k.any_mpfr) out += out.empty() ? "mpfr:BITS" : ", mpfr:BITS";
  return out;
}

Classifier::Classifier(std::string_view kernel, const PrecisionChoice& precision, const KernelOptions& options)
    : info_(nullptr), precision_(precision) {
  const KernelInfo* three = find_kernel(kernel);
  const KernelInfo* many = find_n_kernel(kernel);
  if (!three && !many)
    throw std::invalid_argument("unknown kernel '" + std::string(kernel) + "' (known: " + kernel_names() +
                                "; for any number of contacts: " + names_of(n_kernel_catalog()) + ")");
  if (!(options.zc_epsilon > 0))
    throw std::invalid_argument("epsilon must be a positive number");
  if (many && runs_in(*many, precision.kind)) run_n_ = bind_n_kernel(kernel, precision);
  if (three) {
    info_ = &checked_kernel(kernel_catalog(), kernel, precision, "kernel");
    run_ = find_entry_in(entries(), kernel)->bind(precision, options);
  } else {
    // An N-contact kernel takes a three-contact line as a grasp of N = 3.
    info_ = &checked_kernel(n_kernel_catalog(), kernel, precision, "kernel");
    run_ = [n = run_n_](const Grasp& g, ClassifyStats& s) { return n(n_grasp_of(g), s); };
  }
}

Verdict Classifier::classify(const Grasp& g) {
  if (g.many && !run_n_)
    throw std::invalid_argument("kernel '" + info_->name + "' takes three-contact lines only; an 'n' line needs " +
                                names_of(n_kernel_catalog()));
  const Verdict v = g.many ? run_n_(*g.many, stats_) : run_(g, stats_);
  ++stats_.grasps;
  stats_.force_closure += v == Verdict::ForceClosure;
  stats_.undecided += v == Verdict::Undecided;
  return v;
}

}  // namespace fc
