#pragma once
/// \file
/// SoLutElement: the lookup table that volume renderers below an SoLut classify with.
///
/// Holds the plain table (shapetf::Classification: RGBA entries and the data range they span) by
/// shared pointer, never the node, and a revision that changes whenever the table's contents
/// change, so that a renderer re-uploads its LUT texture only then. Default: no table (NULL),
/// revision 0; a renderer draws nothing without one.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>

#include <Inventor/elements/SoReplacedElement.h>

#include <cstdint>
#include <memory>

/// The lookup table for the volume renderers that follow an SoLut; see the file description.
class SHAPETF_EXPORT SoLutElement : public SoReplacedElement {
  SO_ELEMENT_HEADER(SoLutElement);

public:
  /// Registers the element with Coin (ShapeTF::init() calls it).
  static void initClass();

  /// Starts a traversal with no table (NULL) and revision 0.
  void init(SoState* state) override;
  /// Copies the table and revision of the element below, so that a separator keeps them.
  void push(SoState* state) override;

  /// Sets the table (NULL for none) and its revision for what follows `node` in the traversal.
  static void set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Classification> table,
                  std::uint64_t revision);
  /// The current table, NULL when no SoLut set one.
  static std::shared_ptr<const shapetf::Classification> getTable(SoState* state);
  /// Changes whenever the current table's contents change; 0 without one.
  static std::uint64_t getRevision(SoState* state);

protected:
  ~SoLutElement() override;

private:
  std::shared_ptr<const shapetf::Classification> table_;
  std::uint64_t revision_ = 0;
};
