// The 3D study (the paper's Sec. 6): for each object, Table V (seeded random
// triples through every method, exact verdicts, errors split) and Table VI
// (every triple with and without pair pruning). The objects come from
// study_objects3() (reports/3d/object3.hpp), each with `contacts` contacts
// shared by both tables. No I/O but the verdict cache; the writers are in
// study3d_output.hpp, the figures in figures3d.hpp.
#pragma once

#include <gmpxx.h>

#include <functional>
#include <string>
#include <vector>

#include "reports/3d/object3.hpp"
#include "reports/3d/table5.hpp"
#include "reports/3d/table6.hpp"

namespace fc {

struct Study3Options {
  std::vector<std::string> objects;     // empty (and no mesh_files): the six built-in objects
  std::vector<std::string> mesh_files;  // a user's own meshes, after `objects`
  mpq_class mu = mpq_class(1120, 6351);
  std::size_t contacts = 400;  // C(400, 3) = 10,586,800 triples for Table VI
  std::uint64_t seed = 1;      // contacts and triples
  bool table5 = true, table6 = true;
  Table5Options t5;
  Table6Options t6;
  int threads = 0;
  // A share of the study (one MPI rank's): its units (one table of one
  // object) are numbered in the study's order, object by object, Table V
  // before Table VI; only those with number % parts == part run. The rows of
  // the others stay default but for their object's name, for the caller to
  // fill.
  std::size_t part = 0, parts = 1;
};

struct Study3Result {
  Study3Options options;
  std::vector<Object3Input> objects;
  std::vector<Table5Row> table5;  // one per object (if options.table5), in the objects' order
  std::vector<Table6Row> table6;  // one per object (if options.table6)
  int threads = 1;
  double wall_s = 0;
};

struct Study3Callbacks {
  // "[2/6] octasphere table V ns double", done, total; from one thread at a time.
  std::function<void(const std::string& stage, std::uint64_t done, std::uint64_t total)> progress;
  std::function<void(const std::string& line)> log;
};

Study3Result run_study3d(const Study3Options& options, const Study3Callbacks& callbacks = {});

}  // namespace fc
