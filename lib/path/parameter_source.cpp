#include "path/parameter_source.hpp"

#include <limits>

namespace tss::path {

SourceOutput FollowTimeLaw::next(const SourceInput& input) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {input.desired, ParameterBounds{-inf, inf, -inf, inf, -inf, inf}};
}

}  // namespace tss::path
