// The 3D rate evaluators (physics/rate_evaluator_impl.hpp).
#include "physics/rate_evaluator_impl.hpp"

namespace sph::physics {

template std::unique_ptr<RateEvaluator<3>> make_rate_evaluator<3>(const RateChoice&);

}  // namespace sph::physics
