#pragma once
/// \file
/// Reading and writing .iv files with errors a user can act on. Coin reports read errors through
/// a global handler; these functions install their own for the duration of the call (and put the
/// previous one back), so every message names the file and, where Coin gives it, the line.

#include <ShapeTF/ShapeTFExport.h>

#include <string>
#include <vector>

class SoNode;
class SoSeparator;
class SoType;

namespace ShapeTF {

/// Whether ShapeTF's readers take `path`, checked without letting Coin read it: Inventor ASCII
/// (plain or gzip-compressed) only, refused with what it looks like otherwise ("FILE: a 3D Studio
/// (.3ds) file, not an Inventor file ..."); then constructs Coin 4.0.0 crashes or hangs on, and
/// every file a File or VRMLInline node in it names, the same way (docs/hardening.md).
SHAPETF_EXPORT bool checkIvFile(const std::string& path, std::string* error);

/// Reads a whole .iv file after checkIvFile(). Returns the root (reference count 0, as SoDB::readAll) or NULL with
/// `error` set ("FILE: cannot open ...", "FILE line N: Unknown field ..."). Coin's warnings while
/// reading (for example a type-mismatched field connection) go to `warnings` when given.
SHAPETF_EXPORT SoSeparator* readIvFile(const std::string& path, std::string* error,
                                       std::vector<std::string>* warnings = nullptr);

/// Reads .iv text from memory, with `name` standing for the file in messages. The same checks as
/// checkIvFile() (gzip-compressed text is inflated here); the header line may be left out, then
/// "#Inventor V2.1 ascii" is assumed and line numbers in messages still count from the text's start.
SHAPETF_EXPORT SoSeparator* readIvString(const std::string& text, const std::string& name, std::string* error,
                                         std::vector<std::string>* warnings = nullptr);

/// The first node of `type` (or derived) under `root`, searching fields' nodes too; NULL if none.
SHAPETF_EXPORT SoNode* findFirstNode(SoNode* root, const SoType& type);

/// `root` as .iv ASCII text.
SHAPETF_EXPORT std::string writeIvString(SoNode* root);

/// Writes `root` to `path` through shapetf::writeFileAtomically(): a failed write leaves the old
/// file intact. Returns false with `error` set on failure.
SHAPETF_EXPORT bool writeIvFile(const std::string& path, SoNode* root, std::string* error);

} // namespace ShapeTF

/// checkIvFile() for C callers (the Python module): 1 when `path` may be read; 0 with the reason
/// in `error` (truncated to `errorSize` bytes) when not.
extern "C" SHAPETF_EXPORT int shapetf_check_iv_file(const char* path, char* error, int errorSize);

/// readIvFile() for the Python module: reads `path` and stores the root in `sfNodeField`, an
/// SoSFNode* (void* here so that this header names no Coin type). 1 on success; 0 with the
/// message ("FILE line N: ...") in `error` (truncated to `errorSize` bytes).
extern "C" SHAPETF_EXPORT int shapetf_read_iv_file_into(const char* path, void* sfNodeField, char* error, int errorSize);
