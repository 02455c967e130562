// The 2D rate evaluators (physics/rate_evaluator_impl.hpp).
#include "physics/rate_evaluator_impl.hpp"

namespace sph::physics {

template std::unique_ptr<RateEvaluator<2>> make_rate_evaluator<2>(const RateChoice&);

}  // namespace sph::physics
