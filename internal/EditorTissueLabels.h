#pragma once
// Builder of SoTransferEditor's tissue labels: each primitive's SoTrapezoid::tissue drawn at its
// top edge (issue 17), so that the names a command refers to ("sharpen the vessels") can be seen
// where they apply. Internal, not installed.

#include "EditorSceneNodes.h"

#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TransferFunction.h>

class SoSeparator;

namespace shapetf::internal {

/// Replaces root's children by one SoText2 per named primitive (its string the tissue name),
/// centred over the visible part of its plateau, just above the top edge and its corner draggers,
/// or just below them where the name would rise above the curve area (heights near 1). Where two names would overlap
/// the later one steps down a line (up to three times, then it is left out rather than drawn over
/// the other). Colours: light grey, amber for the selected primitive, dark grey for inactive ones.
/// An unnamed primitive, or one whose plateau lies outside the visible window, draws nothing.
/// Labels are unpickable: presses go to the draggers below them.
void buildTissueLabels(SoSeparator* root, const TransferFunction& tf, const EditorView& view, int selected,
                       const ScreenMetrics& screen);

} // namespace shapetf::internal
