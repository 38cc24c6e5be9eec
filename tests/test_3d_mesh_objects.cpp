// The six built-in objects: each found, read exactly, closed, outward and of
// a size the study can sample; a missing mesh folder names the package.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>

#include "corpus/3d/builtin_objects3.hpp"
#include "corpus/3d/closed_mesh3.hpp"
#include "corpus/3d/mesh_file3.hpp"
#include "corpus/3d/surface_sampler3.hpp"
#include "test_support.hpp"

TEST_CASE("builtin objects: six distinct closed meshes of a few thousand faces", "[3d][mesh]") {
  REQUIRE(fc::builtin_objects3().size() == 6);
  std::set<std::string> names;
  for (const fc::BuiltinObject3& o : fc::builtin_objects3()) {
    INFO(o.name);
    names.insert(o.name);
    CHECK(fc::find_object3(o.name) == &o);
    const fc::TriangleMesh3 m = fc::load_object3(o.name);  // throws if not closed
    CHECK(m.name == o.name);
    CHECK(m.triangles.size() >= 1000);
    CHECK(m.triangles.size() <= 20000);
    CHECK(sgn(fc::signed_volume6(m)) > 0);
    // Closed surfaces of genus g: V - E + F = 2 - 2g, E = 3F/2, so F is even.
    CHECK(m.triangles.size() % 2 == 0);
    CHECK(fc::sample_contacts(m, 5, 1).size() == 5);
  }
  CHECK(names.size() == 6);
  CHECK(fc::find_object3("teapot") == nullptr);
  CHECK_THROWS_WITH(fc::load_object3("teapot"), Catch::Contains("unknown object 'teapot'"));
}

TEST_CASE("builtin objects: a missing mesh names the package", "[3d][mesh]") {
  fc::test::TempDir empty("meshdir");
  const char* old = std::getenv("FCSTUDY_MESH_DIR");
  const std::string saved = old ? old : "";
  setenv("FCSTUDY_MESH_DIR", empty.path.c_str(), 1);
  CHECK(fc::mesh_search_path3() == std::vector<std::string>{empty.path.string()});
  CHECK_THROWS_WITH(fc::load_object3("elephant"),
                    Catch::StartsWith("elephant.off: mesh of object 'elephant' not found") &&
                        Catch::Contains("libcgal-demo"));
  if (old) setenv("FCSTUDY_MESH_DIR", saved.c_str(), 1);
  else unsetenv("FCSTUDY_MESH_DIR");
}
