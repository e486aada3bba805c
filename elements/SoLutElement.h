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

class SHAPETF_EXPORT SoLutElement : public SoReplacedElement {
  SO_ELEMENT_HEADER(SoLutElement);

public:
  static void initClass();

  void init(SoState* state) override;
  void push(SoState* state) override;

  static void set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Classification> table,
                  std::uint64_t revision);
  /// The current table, NULL when no SoLut set one.
  static std::shared_ptr<const shapetf::Classification> getTable(SoState* state);
  static std::uint64_t getRevision(SoState* state);

protected:
  ~SoLutElement() override;

private:
  std::shared_ptr<const shapetf::Classification> table_;
  std::uint64_t revision_ = 0;
};
