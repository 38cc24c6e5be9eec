// The paper's published Tables I-IV set beside ours, and the generated text
// comparing the two (comparison.md).
#pragma once

#include <iosfwd>

#include "reports/study.hpp"

namespace fc {

// The paper's Tables I-IV beside ours (paper / ours) for the mus the paper
// used, then the written comparison (write_comparison_text).
void write_paper_comparison(std::ostream& out, const StudyResult& r);

// The generated prose alone: ranking by mean time ratio, paper's order vs
// ours; which kernels err in the paper vs ours; what is and is not comparable.
void write_comparison_text(std::ostream& out, const StudyResult& r);

}  // namespace fc
