// Our Tables I-IV of a study, in Markdown (tables.md).
#pragma once

#include <iosfwd>

#include "reports/study.hpp"

namespace fc {

// Per mu: running time (NS in seconds, the others in % of NS, mean row),
// errors (exact force-closure count, each kernel's errors, total row) and
// the split of the errors into input rounding / arithmetic.
void write_markdown_tables(std::ostream& out, const StudyResult& r);

}  // namespace fc
