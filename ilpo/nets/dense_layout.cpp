#include "ilpo/nets/dense_layout.h"

#include "ilpo/nets/encoder.h"
#include "ilpo/nets/standardizer.h"

namespace ilpo::nets {

MaybeDenseLayout classifier_layout(const StandardizerImpl& standardizer, const EncoderImpl& encoder,
                                   int64_t inputs, std::vector<DenseLayer> head, double leak) {
  std::vector<DenseLayer> tower = encoder.dense_layers();
  if (tower.empty()) return std::nullopt;
  tower.back().lrelu = true;
  DenseClassifierLayout layout;
  layout.inputs = inputs;
  layout.mean = standardizer.mean();
  layout.stddev = standardizer.std();
  layout.tower = std::move(tower);
  layout.head = std::move(head);
  layout.leak = static_cast<float>(leak);
  return layout;
}

}  // namespace ilpo::nets
