// The built-in 3D objects and where their files are found (what and why:
// corpus/3d/builtin_objects3.hpp).
#include "corpus/3d/builtin_objects3.hpp"

#include <cstdlib>
#include <filesystem>

#include "corpus/3d/mesh_file3.hpp"

#ifndef FC_MESH_BUILD_DIR
#define FC_MESH_BUILD_DIR ""
#endif
#ifndef FC_MESH_INSTALL_DIR
#define FC_MESH_INSTALL_DIR ""
#endif

namespace fc {

const std::vector<BuiltinObject3>& builtin_objects3() {
  // The file list is repeated in CMakeLists.txt (FC_BUILTIN_MESHES), which
  // extracts them; a test loads every object, so the two cannot drift apart.
  static const std::vector<BuiltinObject3> objects = {
      {"elephant", "elephant.off", "smooth organic body, convex and saddle regions, thin trunk and tail"},
      {"fandisk", "fandisk.off", "mechanical CAD part: large flat faces, sharp creases, concave channel"},
      {"hand", "hand.off", "thin parts: five slender fingers, many contacts face each other closely"},
      {"knot", "knot.off", "trefoil tube: curved everywhere, non-convex, genus 1, no flat face"},
      {"pinion", "pinion.off", "gear: many small flat teeth faces in few directions, a bore (genus 1)"},
      {"femur", "femur.off", "long slender bone with knobby ends: elongated, most area on a thin shaft"},
  };
  return objects;
}

const BuiltinObject3* find_object3(const std::string& name) {
  for (const BuiltinObject3& o : builtin_objects3())
    if (o.name == name) return &o;
  return nullptr;
}

std::vector<std::string> mesh_search_path3() {
  const char* env = std::getenv("FCSTUDY_MESH_DIR");
  if (env && *env) return {env};
  std::vector<std::string> dirs;
  for (const char* d : {FC_MESH_BUILD_DIR, FC_MESH_INSTALL_DIR})
    if (*d) dirs.push_back(d);
  return dirs;
}

TriangleMesh3 load_object3(const std::string& name) {
  const BuiltinObject3* o = find_object3(name);
  if (!o) {
    std::string known;
    for (const BuiltinObject3& b : builtin_objects3()) known += (known.empty() ? "" : ", ") + b.name;
    throw MeshFileError("unknown object '" + name + "' (known: " + known + ")");
  }
  const std::vector<std::string> dirs = mesh_search_path3();
  std::string looked;
  for (const std::string& d : dirs) {
    const std::filesystem::path file = std::filesystem::path(d) / o->file;
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec)) {
      TriangleMesh3 mesh = read_mesh_file(file.string());
      mesh.name = o->name;
      return mesh;
    }
    looked += (looked.empty() ? "" : ", ") + d;
  }
  throw MeshFileError(o->file + ": mesh of object '" + o->name + "' not found (looked in " +
                      (looked.empty() ? std::string("no folder") : looked) +
                      "); it comes from Debian's libcgal-demo package: install it (scripts/install-deps.sh) and "
                      "re-run cmake, or set FCSTUDY_MESH_DIR to a folder holding it");
}

}  // namespace fc
