#pragma once
// The thesis's twelve CTA transfer functions (iv/tf/cta_NN.iv) as the SoPCA tests read them and
// train an SoPCA on them through its fields.

#include <functional>

class SoPCA;
class SoTFParams1D;

namespace shapetf::test {

/// CTA_i (ctaPath(i), i in 1..12) read as an SoTFParams1D, referenced (unref it when done);
/// REQUIREs that the file reads, with the reader's message.
SoTFParams1D* loadCta(int i);

/// Saves CTA_first, ..., CTA_last (counting up, or down where last < first) into `pca`: each is
/// set as its params and saved with its save field, then `afterSave(i)` runs (when given).
/// `pca`'s params is left at CTA_last.
void saveCtas(SoPCA& pca, int first, int last, const std::function<void(int)>& afterSave = {});

} // namespace shapetf::test
