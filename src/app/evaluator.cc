#include "src/app/evaluator.h"

namespace ninatune::app {

std::unique_ptr<tuners::BatchEvaluator> MakeEvaluator(int threads) {
  return tuners::MakeOpenMpEvaluator(threads);
}

bool IsOutputProcess() { return true; }

}  // namespace ninatune::app
