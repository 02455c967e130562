// The 1D rate evaluators (physics/rate_evaluator_impl.hpp).
#include "physics/rate_evaluator_impl.hpp"

namespace sph::physics {

template std::unique_ptr<RateEvaluator<1>> make_rate_evaluator<1>(const RateChoice&);

}  // namespace sph::physics
