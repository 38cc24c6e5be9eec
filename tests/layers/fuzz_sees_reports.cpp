// Compiled by the `layers_enforced` test, which requires it NOT to compile:
// fuzz/ and reports/ are sibling layers, so a header of one is not on the
// other's include path.
#include "reports/study.hpp"

int fc_layers_probe_sideways() { return 0; }
