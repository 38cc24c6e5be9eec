#include "reports/3d/object3.hpp"

#include <stdexcept>

#include "reports/3d/stand_in_objects3.hpp"

namespace fc {

std::vector<Contact3> circular_contacts(const Object3Input& o, const mpq_class& mu) {
  std::vector<Contact3> out;
  out.reserve(o.contacts.size());
  for (const SurfaceContact3& c : o.contacts) out.push_back(Contact3::circular(c.p, c.n, mu));
  return out;
}

std::vector<std::string> study_object3_names() {
  std::vector<std::string> names;
  for (const TriangleMesh3& m : stand_in_meshes3()) names.push_back(m.name);
  return names;
}

std::vector<Object3Input> study_objects3(const std::vector<std::string>& names, std::size_t n, std::uint64_t seed) {
  const std::vector<TriangleMesh3> meshes = stand_in_meshes3();
  std::vector<Object3Input> out;
  auto add = [&](const TriangleMesh3& m) { out.push_back({m.name, m, stand_in_contacts(m, n, seed)}); };
  if (names.empty()) {
    for (const TriangleMesh3& m : meshes) add(m);
    return out;
  }
  for (const std::string& name : names) {
    const TriangleMesh3* found = nullptr;
    for (const TriangleMesh3& m : meshes)
      if (m.name == name) found = &m;
    if (!found) {
      std::string known;
      for (const std::string& k : study_object3_names()) known += (known.empty() ? "" : ", ") + k;
      throw std::invalid_argument("unknown 3D object '" + name + "' (known: " + known + ")");
    }
    add(*found);
  }
  return out;
}

}  // namespace fc
