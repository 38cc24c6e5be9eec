// Compiled by the `layers_enforced` test as the control: code of the fuzz
// layer may include the kernels and support layers it links.
#include "kernels/registry.hpp"
#include "support/parallel.hpp"

int fc_layers_probe_allowed() { return static_cast<int>(fc::kernel_catalog().size()); }
