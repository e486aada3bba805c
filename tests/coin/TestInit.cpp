// ShapeTF::init() and the C entry point used by Python through ctypes.
#include <catch2/catch.hpp>

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/SoDB.h>

#include <dlfcn.h>

TEST_CASE("init registers the types under their unqualified names and is idempotent", "[coin][init]") {
  REQUIRE(ShapeTF::isInitialized());
  const SoType before = SoType::fromName("SoTFParams1D");
  CHECK(before == SoTFParams1D::getClassTypeId());
  const int typesBefore = SoType::getNumTypes();
  ShapeTF::init();
  shapetf_init();
  CHECK(SoType::getNumTypes() == typesBefore);
  CHECK(SoType::fromName("SoTFParams1D") == before);
  for (const char* name : {"SoTrapezoid", "SoGlobalLUT", "SoTFParams1D", "SoLUT1D"}) {
    INFO(name);
    const SoType t = SoType::fromName(name);
    CHECK(t != SoType::badType());
    CHECK(t.canCreateInstance());
  }
}

TEST_CASE("the shared library exports shapetf_init as a C symbol", "[coin][init]") {
  void* handle = dlopen(SHAPETF_LIBRARY, RTLD_NOW | RTLD_GLOBAL);
  INFO((handle ? "" : dlerror()));
  REQUIRE(handle);
  using InitFunction = void (*)();
  auto init = reinterpret_cast<InitFunction>(dlsym(handle, "shapetf_init"));
  REQUIRE(init);
  init();
  CHECK(SoType::fromName("SoLUT1D") == SoLUT1D::getClassTypeId());
  dlclose(handle);
}
