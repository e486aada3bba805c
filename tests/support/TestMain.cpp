// The Catch2 runner of every test layer: Coin and ShapeTF are initialized once before any test.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <ShapeTF/ShapeTF.h>

int main(int argc, char* argv[]) {
  ShapeTF::init();
  return Catch::Session().run(argc, argv);
}
