#pragma once
/// \file
/// SoTFCommand: applies an English command ("sharpen the vessels", "make the bone less opaque",
/// "shift bone up 50 HU") to a transfer-function description (thesis 8.3). The grammar is in
/// core/TfCommand.h, what each command does to the parameters in core/TfCommandEffect.h; both are
/// documented with examples in docs/semantic.md.
///
/// A data node: it is never traversed; put it anywhere (or nowhere) in the graph. Setting
/// `command` schedules the command: a field sensor on the delay queue runs it (not notify()), so
/// several writes before the next idle moment run the last text once. Reading or copying the
/// node never runs the command it holds.
///
/// Fields:
///   - params (SoSFNode): the SoTFParams1D the command edits in place. Default NULL.
///   - command (SoSFString): the command text. Each write runs it (see above); "" does nothing.
///     Default "".
///   - pca (SoSFNode): an optional SoPCA. With a model, "reset" goes back to its mean (its heights
///     limited and trapezoids repaired as for slider output), and `constrain` uses it. Default NULL.
///   - constrain (SoSFBool): with `pca` holding a model, the changed TF is replaced by the nearest
///     output of the model (core/ModelConstraint.h), so a command never leaves what the experts'
///     model can produce. Without a model a constrained command is refused. Default FALSE.
///   - vocabulary (SoSFString): path of a tissue vocabulary file (format in
///     core/TissueVocabulary.h); "" uses the built-in iv/tissues.vocab. The tissue names of the
///     edited TF are always understood as well. Default "".
/// Output fields (written by the node):
///   - status (SoSFString): what the last command did, or why it changed nothing (the words not
///     understood, followed by the whole vocabulary).
///   - accepted (SoSFBool): whether the last command changed the description (TRUE also when it was
///     understood but reached a limit that left the values as they were). Default FALSE.
///   - unconstrainedDistance, constrainedDistance (SoSFFloat): with `constrain`, the distance of the
///     command's own result and of the constrained TF to the model's subspace M + span(P), in
///     parameter units (normalized positions and opacity). 0 otherwise.
///   - constraintMove (SoSFFloat): how far the constraint moved the command's result, same units.
///
/// "reset" without a model goes back to the description as it was before the first command the
/// node ran on it (taken again whenever `params` points to another node).
///
/// File format / defaults:
/// \code
/// SoTFCommand {
///   params NULL
///   command ""
///   pca NULL
///   constrain FALSE
///   vocabulary ""
///   status ""
///   accepted FALSE
///   unconstrainedDistance 0
///   constrainedDistance 0
///   constraintMove 0
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction.h>

#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <memory>
#include <string>

class SoFieldSensor;
class SoSensor;

/// Applies English commands to an SoTFParams1D; see the file description.
class SHAPETF_EXPORT SoTFCommand : public SoNode {
  SO_NODE_HEADER(SoTFCommand);

public:
  /// Registers the class with Coin, and SoTFParams1D and SoPCA (ShapeTF::init() calls it; further
  /// calls return at once).
  static void initClass();
  /// A node with the defaults of the File format block; attaches the sensor on `command`.
  SoTFCommand();
  SoTFCommand(const SoTFCommand&) = delete;
  SoTFCommand& operator=(const SoTFCommand&) = delete;

  /// The SoTFParams1D the command edits in place; another node type (or NULL) refuses the command
  /// with a status naming the type. Default NULL.
  SoSFNode params;
  /// The command text; each write (even of the same text) schedules a run, "" does nothing.
  /// Default "".
  SoSFString command;
  /// An optional SoPCA (another node type is ignored). With a model, "reset" goes to its mean, and
  /// `constrain` uses it; a model whose parameter count is not 5 x the trapezoids refuses every
  /// command. Default NULL.
  SoSFNode pca;
  /// TRUE: the changed TF is replaced by the nearest output of the model in `pca`; without a
  /// model every command is refused. Default FALSE.
  SoSFBool constrain;
  /// Path of a tissue vocabulary file; "" uses the built-in one. Read again at every command; a
  /// file that cannot be read refuses the command ("vocabulary ..." in status). Default "".
  SoSFString vocabulary;
  /// Output: what the last command did, or why it changed nothing; starts with the command in
  /// quotes. Default "".
  SoSFString status;
  /// Output: whether the last command changed the description (see the file description). Only
  /// written when its value changes, so it notifies once per change. Default FALSE.
  SoSFBool accepted;
  /// Output: with `constrain`, the distance of the command's own result to the model's subspace
  /// (parameter units); reset to 0 at the start of every command. Default 0.
  SoSFFloat unconstrainedDistance;
  /// Output: with `constrain`, the distance of the constrained TF to the subspace; 0 otherwise.
  /// Default 0.
  SoSFFloat constrainedDistance;
  /// Output: with `constrain`, how far the constraint moved the command's result (parameter
  /// units); 0 otherwise. Default 0.
  SoSFFloat constraintMove;

  /// Runs `text` now (what the sensor does with `command`, here also for ""), on the calling
  /// thread (Coin's: it reads and writes other nodes); sets the outputs and returns `accepted`.
  /// The description is changed only when the command succeeds, through
  /// SoTFParams1D::setFromModel(). Refusals (no SoTFParams1D, an unreadable vocabulary, a
  /// command not understood or not applicable, a model that does not fit) are reported in
  /// `status` and `accepted`, not thrown.
  bool apply(const std::string& text);

protected:
  /// Releases the snapshot's reference on the last `params` node.
  ~SoTFCommand() override;
  /// Reads the fields and unschedules the sensor: a command stored in a file is not run.
  SbBool readInstance(SoInput* in, unsigned short flags) override;
  /// Copies the fields and unschedules the sensor: copy() does not run the command either.
  void copyContents(const SoFieldContainer* from, SbBool copyConnections) override;

private:
  static void commandChanged(void* data, SoSensor* sensor);
  void finish(bool ok, const std::string& message);

  std::unique_ptr<SoFieldSensor> sensor_;
  SoNode* snapshotOf_ = nullptr; // the params node the snapshot was taken of (referenced)
  shapetf::TransferFunction snapshot_;
};
