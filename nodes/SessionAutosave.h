#pragma once
/// \file
/// SessionAutosave: keeps a copy of the current transfer function and PCA set in a folder while
/// an application runs, so that after a crash the next start can offer them back.
///
/// The folder holds `autosave.iv` (an SoSeparator with the description, an SoTFParams1D or
/// SoTFParams2D, and the SoPCA, written
/// through writeIvFile(), so always whole) and `running.lock` while a session is open. A session
/// that ends with finish() removes both; one that crashes leaves them, and the next
/// SessionAutosave on the folder reports hasRecovery(). Nothing here changes the nodes it saves.

#include <ShapeTF/ShapeTFExport.h>

#include <string>

class SoPCA;
class SoTFParams;

namespace ShapeTF {

/// Autosave and crash recovery of the app's TF and PCA set (docs/hardening.md); see the file description.
class SHAPETF_EXPORT SessionAutosave {
public:
  /// Looks at `directory` (created if missing) for what an earlier session left.
  explicit SessionAutosave(std::string directory);
  ~SessionAutosave() = default;
  SessionAutosave(const SessionAutosave&) = delete;
  SessionAutosave& operator=(const SessionAutosave&) = delete;

  /// True when an earlier session left an autosave without ending cleanly.
  bool hasRecovery() const { return recovery_; }
  /// The autosave file: `directory`/autosave.iv.
  std::string autosavePath() const { return directory_ + "/autosave.iv"; }

  /// Reads the earlier session's autosave; the nodes come back referenced (unref them), either
  /// may be NULL when it was not saved. False with `error` when the file cannot be read.
  /// The description is the first SoTFParams (of either kind) of the file.
  bool readRecovery(SoTFParams** tf, SoPCA** pca, std::string* error) const;

  /// Marks this session as running. False with `error` when the folder cannot be written.
  bool begin(std::string* error);
  /// Writes `tf` and `pca` (either may be NULL) when they differ from the last save. Returns
  /// false with `error` on a failed write (the previous autosave stays).
  bool save(SoTFParams* tf, SoPCA* pca, std::string* error);
  /// A clean end: removes the autosave and the lock.
  void finish();

private:
  std::string directory_;
  std::string lastText_;
  bool recovery_ = false;
  bool running_ = false;
};

} // namespace ShapeTF
