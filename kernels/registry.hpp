// The catalogue of kernels by name, and a Classifier that binds a kernel to a
// precision chosen at run time (the command line's --kernel / --precision).
// Each (kernel, precision) pair is a separate compile-time instantiation;
// this file is the switchboard between them, so the command line, the fuzz
// campaigns and the study runner all name kernels the same way.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/evaluate.hpp"

namespace fc {

struct PrecisionChoice {
  enum class Kind { Double, Interval, Exact, Filtered, Mpfr };
  Kind kind = Kind::Double;
  int bits = 0;  // Kind::Mpfr only
  std::string name() const;  // "double", ..., "mpfr:200"
};

// Parses "double", "interval", "exact", "filtered" or "mpfr:BITS" (2..100000).
std::optional<PrecisionChoice> parse_precision(std::string_view text, std::string* why);

// A kernel's double instantiation as a plain function, for callers that
// time kernels on prepared inputs (the benchmark, the study).
using DoubleKernelFn = bool (*)(const ConeGrasp<double>&);

struct KernelInfo {
  std::string name;
  std::string summary;     // one line
  std::string source;      // the paper or library it comes from
  std::vector<PrecisionChoice::Kind> precisions;
  bool any_mpfr = false;   // accepts mpfr:BITS
  std::string blind_spot;  // what it cannot distinguish, or ""
  DoubleKernelFn double_fn = nullptr;  // set iff it runs in double
};

const std::vector<KernelInfo>& kernel_catalog();
const KernelInfo* find_kernel(std::string_view name);
std::string precision_list(const KernelInfo& k);  // "double, interval, ..."
std::string kernel_names();                       // "ns, ns-hom, ...", catalogue order
// Whether the kernel has a build in that precision (mpfr:BITS: any_mpfr).
bool runs_in(const KernelInfo& k, PrecisionChoice::Kind kind);

// For any catalogue (this one, the 3D one): the names, comma-separated, and
// the kernel `name` if it runs in `precision`; else std::invalid_argument
// naming what is wrong and what is allowed (`what`: "kernel", "3D kernel").
std::string names_of(const std::vector<KernelInfo>& catalog);
const KernelInfo* find_in(const std::vector<KernelInfo>& catalog, std::string_view name);  // nullptr if absent
const KernelInfo& checked_kernel(const std::vector<KernelInfo>& catalog, std::string_view name,
                                 const PrecisionChoice& precision, const char* what);

// Counters a classification run reports with --stats.
struct ClassifyStats {
  std::uint64_t grasps = 0;
  std::uint64_t force_closure = 0;
  std::uint64_t undecided = 0;
  FilterStats filter;                    // filtered policy only
  std::uint64_t library_precision_errors = 0;  // qhull's precision errors
};

// Parameters of the kernels that have any.
struct KernelOptions {
  double zc_epsilon = 1e-6;  // zc's termination tolerance (ZC_DEFAULT_EPSILON)
};

class Classifier {
 public:
  // Throws std::invalid_argument, with a message naming what is wrong and what
  // is allowed, for an unknown kernel or a precision the kernel refuses. The
  // kernel may be a three-contact one (this catalogue) or an N-contact one
  // (kernels/n/registry_n.hpp); a name in both (hull-exact, qhull) runs the
  // matching one on each line kind.
  Classifier(std::string_view kernel, const PrecisionChoice& precision, const KernelOptions& options = {});
  // Throws std::invalid_argument for an N-contact grasp (Grasp::many) when
  // the kernel takes three contacts only.
  Verdict classify(const Grasp& g);
  const ClassifyStats& stats() const { return stats_; }
  const KernelInfo& kernel() const { return *info_; }
  const PrecisionChoice& precision() const { return precision_; }

 private:
  const KernelInfo* info_;
  PrecisionChoice precision_;
  ClassifyStats stats_;
  std::function<Verdict(const Grasp&, ClassifyStats&)> run_;
  std::function<Verdict(const NGrasp&, ClassifyStats&)> run_n_;  // empty: no N-contact build
};

}  // namespace fc
