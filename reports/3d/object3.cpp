#include "reports/3d/object3.hpp"

#include <stdexcept>

#include "corpus/3d/builtin_objects3.hpp"
#include "corpus/3d/mesh_file3.hpp"
#include "corpus/3d/surface_sampler3.hpp"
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
  for (const BuiltinObject3& b : builtin_objects3()) names.push_back(b.name);
  return names;
}

std::vector<std::string> stand_in_object3_names() {
  std::vector<std::string> names;
  for (const TriangleMesh3& m : stand_in_meshes3()) names.push_back(m.name);
  return names;
}

namespace {

bool is_stand_in(const std::string& name) {
  for (const std::string& k : stand_in_object3_names())
    if (k == name) return true;
  return false;
}

}  // namespace

void check_object3_names(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (find_object3(name) || is_stand_in(name)) continue;
    std::string known;
    for (const std::string& k : study_object3_names()) known += (known.empty() ? "" : ", ") + k;
    for (const std::string& k : stand_in_object3_names()) known += ", " + k;
    throw std::invalid_argument("unknown 3D object '" + name + "' (known: " + known +
                                "; or a mesh file of your own with --mesh FILE)");
  }
}

std::vector<Object3Input> study_objects3(const std::vector<std::string>& names, std::size_t n, std::uint64_t seed,
                                         const std::vector<std::string>& mesh_files) {
  check_object3_names(names);
  std::vector<std::string> chosen = names;
  if (chosen.empty() && mesh_files.empty()) chosen = study_object3_names();
  std::vector<Object3Input> out;
  for (const std::string& name : chosen) {
    if (is_stand_in(name)) {
      for (const TriangleMesh3& m : stand_in_meshes3())
        if (m.name == name) out.push_back({name, m, stand_in_contacts(m, n, seed)});
      continue;
    }
    TriangleMesh3 m = load_object3(name);
    std::vector<SurfaceContact3> contacts = sample_contacts(m, n, seed);
    out.push_back({name, std::move(m), std::move(contacts)});
  }
  for (const std::string& path : mesh_files) {
    TriangleMesh3 m = read_mesh_file(path);
    std::vector<SurfaceContact3> contacts = sample_contacts(m, n, seed);
    std::string name = m.name;
    out.push_back({std::move(name), std::move(m), std::move(contacts)});
  }
  return out;
}

}  // namespace fc
