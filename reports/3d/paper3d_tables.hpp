// The paper's Tables V and VI (Sec. 6) as data, typed in from its text, so
// that the 3D study can set its numbers beside them. Objects (a)-(f) of its
// Fig. 11 (not named in the text); 10-degree friction cones; an Intel Core
// i7 3.4 GHz, one thread.
//   Table V: seconds for 10^7 random triples (no pruning), GJK, ZC, ZW on a
//   16-sided pyramid, NS with the plane intersection.
//   Table VI: all C(400, 3) = 10,586,800 triples of about 400 contacts (the
//   text says "approximately 500"; the unpruned count is C(400, 3)): the
//   number of force-closure triples, tests executed and seconds with
//   pruning, the same without. Row (f)'s "36,8286" is read as 368,286.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fc {

struct PaperTable5Row {
  char object;
  double gjk_s, zc_s, zw_s, ns_s;
};

struct PaperTable6Row {
  char object;
  std::uint64_t force_closure, pruned_exec;
  double pruned_s;
  std::uint64_t unpruned_exec;
  double unpruned_s;
};

const std::vector<PaperTable5Row>& paper_table5();
const std::vector<PaperTable6Row>& paper_table6();

}  // namespace fc
