#pragma once
// The network tests' scene set-up: a shipped network (iv/networks/<name>.iv) read for the test's
// life, its named nodes, and its offscreen render compared with tests/reference/network-<name>.png.
#include <catch2/catch.hpp>

#include <Inventor/SbName.h>
#include <Inventor/nodes/SoNode.h>

#include <cstdint>
#include <string>
#include <vector>

class SoSeparator;

namespace shapetf::test {

/// The size of the network references.
constexpr int kNetworkWidth = 320;
constexpr int kNetworkHeight = 150;

class NetworkFixture {
public:
  /// Reads iv/networks/<name>.iv (REQUIREd) and CHECKs that reading warned nothing.
  explicit NetworkFixture(const std::string& name);
  ~NetworkFixture();
  NetworkFixture(const NetworkFixture&) = delete;
  NetworkFixture& operator=(const NetworkFixture&) = delete;

  /// The node DEF'd `name`, REQUIREd to exist and to be a T.
  template <class T> static T* get(const char* name) {
    SoNode* n = SoNode::getByName(name);
    INFO(name);
    REQUIRE(n);
    REQUIRE(n->isOfType(T::getClassTypeId()));
    return static_cast<T*>(n);
  }

  SoSeparator* root = nullptr;
};

/// `root` rendered offscreen at the references' size (RGB rows bottom to top).
std::vector<std::uint8_t> renderNetwork(SoNode* root);

/// Writes `image`, network `name` rendered, to a fresh folder of the build tree (a new reference is
/// made by copying it to tests/reference after looking at it) and CHECKs it against the reference:
/// PSNR > 30 dB. Returns the folder.
std::string checkAgainstReference(const std::vector<std::uint8_t>& image, const std::string& name);

} // namespace shapetf::test
