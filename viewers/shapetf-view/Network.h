#pragma once
// A RadBuilder-style network (.iv) opened in shapetf-view: the scene and the nodes the panels bind
// to. Plain Coin, no Qt: every failure is returned as a message naming the file or field.

#include <string>

class SoLoadRaw;
class SoPCA;
class SoSeparator;
class SoTFEditorGUI;
class SoTFParams1D;
class SoTransferEditor;

namespace shapetf::view {

class Network {
public:
  Network() = default;
  ~Network();
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  /// Reads `path`. On failure returns false with `error` set and keeps the network it had.
  /// A network needs an SoTransferEditor; without an SoTFEditorGUI one is added and attached
  /// (so basic networks get the panel too).
  bool open(const std::string& path, std::string* error);
  /// Writes the whole network (atomically). False with `error` on failure.
  bool save(const std::string& path, std::string* error) const;
  /// Points the loader at `file` ("" = the built-in phantom) and loads now. On failure the loader
  /// keeps its previous volume and fileName; false with SoLoadRaw's errorMessage.
  bool setVolume(const std::string& file, std::string* error);

  const std::string& path() const { return path_; }
  SoSeparator* root() const { return root_; }
  SoTFEditorGUI* gui() const { return gui_; }
  SoTransferEditor* editor() const { return editor_; }
  SoTFParams1D* description() const;
  SoPCA* pca() const { return pca_; }            // NULL in networks without one
  SoLoadRaw* loader() const { return loader_; }  // NULL in networks without one

private:
  void clear();

  std::string path_;
  SoSeparator* root_ = nullptr;
  SoTFEditorGUI* gui_ = nullptr;
  SoTransferEditor* editor_ = nullptr;
  SoPCA* pca_ = nullptr;
  SoLoadRaw* loader_ = nullptr;
};

} // namespace shapetf::view
