#include "plots/style.hpp"

#include <utility>

namespace tss::plots {

render::Series bound_series(Bound side, std::string name, std::span<const double> t,
                            std::span<const double> y) {
  const render::Colour colour = render::lighten(render::palette(side == Bound::upper ? 3 : 4), 0.3f);
  return {std::move(name), t, y, colour, render::LineStyle::bound};
}

}  // namespace tss::plots
