#!/usr/bin/env bash
# The layer rule holds in the build: code that links fc_fuzz compiles against
# kernels/ and support/ (the control), and an include of reports/ from it
# fails because the header is not found — not for any other reason.
set -u
build=$1
if ! out=$(cmake --build "$build" --target fc_layers_probe_allowed 2>&1); then
  echo "FAIL: the control probe (fuzz including kernels/, support/) does not build:"
  echo "$out" | tail -20
  exit 1
fi
if out=$(cmake --build "$build" --target fc_layers_probe_sideways 2>&1); then
  echo "FAIL: fuzz/ code including reports/study.hpp compiled; the layers are not enforced"
  exit 1
fi
if ! echo "$out" | grep -q "reports/study.hpp: No such file"; then
  echo "FAIL: the sideways probe failed, but not for a missing header:"
  echo "$out" | tail -20
  exit 1
fi
echo "layers enforced: fuzz/ sees kernels/ and support/, not reports/"
