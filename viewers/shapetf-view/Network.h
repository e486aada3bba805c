#pragma once
// A RadBuilder-style network (.iv) opened in shapetf-view: the scene and the nodes the panels bind
// to. Plain Coin, no Qt: every failure is returned as a message naming the file or field.

#include <functional>
#include <memory>
#include <string>

class SoFieldSensor;
class SoLoadRaw;
class SoSensor;
class SoPCA;
class SoSeparator;
class SoTFEditorGUI;
class SoTFParams;
class SoTransferEditor;

namespace shapetf::view {

class Network {
public:
  Network();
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
  /// The same on the loader's worker thread (the app's loaders are asynchronous): returns at once,
  /// true when the load started. While it runs, `progress` gets the fraction done; when it ends,
  /// `done` gets true, or false with SoLoadRaw's errorMessage (the previous volume and fileName are
  /// kept, as by setVolume()). Both are called on the main thread, from Coin's sensor queue. A new
  /// call or open() supersedes a running one (its `done` is not called); so does the loader's
  /// `cancel`, which calls `done` with the "loading cancelled" message.
  bool setVolumeInBackground(const std::string& file, std::function<void(float)> progress,
                             std::function<void(bool, const std::string&)> done, std::string* error);

  const std::string& path() const { return path_; }
  SoSeparator* root() const { return root_; }
  SoTFEditorGUI* gui() const { return gui_; }
  SoTransferEditor* editor() const { return editor_; }
  /// The description the GUI node edits (SoTFParams1D or SoTFParams2D), NULL when none.
  SoTFParams* description() const;
  SoPCA* pca() const { return pca_; }            // NULL in networks without one
  SoLoadRaw* loader() const { return loader_; }  // NULL in networks without one

private:
  void clear();
  static void loaderStatusChanged(void* data, SoSensor* sensor);

  std::string path_;
  SoSeparator* root_ = nullptr;
  SoTFEditorGUI* gui_ = nullptr;
  SoTransferEditor* editor_ = nullptr;
  SoPCA* pca_ = nullptr;
  SoLoadRaw* loader_ = nullptr;
  // A background load in flight: what to restore on failure and whom to tell.
  std::unique_ptr<SoFieldSensor> loadSensor_;
  std::string previousVolume_;
  std::function<void(bool, const std::string&)> loadDone_;
};

} // namespace shapetf::view
