#include "reports/3d/paper3d_tables.hpp"

namespace fc {

const std::vector<PaperTable5Row>& paper_table5() {
  static const std::vector<PaperTable5Row> rows = {
      {'a', 167.67, 391.11, 1098.96, 37.54}, {'b', 90.46, 300.99, 995.03, 35.09},
      {'c', 65.84, 287.94, 973.84, 34.14},   {'d', 68.07, 303.33, 994.90, 33.77},
      {'e', 67.02, 290.84, 969.43, 33.80},   {'f', 134.18, 349.67, 1072.47, 36.61},
  };
  return rows;
}

const std::vector<PaperTable6Row>& paper_table6() {
  static const std::vector<PaperTable6Row> rows = {
      {'a', 133150, 402136, 6.82, 10586800, 33.99}, {'b', 22370, 140789, 3.08, 10586800, 30.76},
      {'c', 8525, 79500, 2.24, 10586800, 30.38},    {'d', 11331, 74492, 2.12, 10586800, 30.41},
      {'e', 7517, 64359, 2.10, 10586800, 30.72},    {'f', 118177, 368286, 6.09, 10586800, 33.40},
  };
  return rows;
}

}  // namespace fc
