#pragma once
// What the figures of the project share: the look of a bound (a limit) and the size of a PNG
// figure.

#include <span>
#include <string>

#include "render/figure.hpp"
#include "render/figure_renderer.hpp"

namespace tss::plots {

// PNG figures are sized like a journal page figure: readable when shown at half size.
constexpr int kPageWidth = 1200;
constexpr int kPageHeight = 900;
constexpr render::FigureStyle kPageStyle{.font_scale = 150};

enum class Bound { upper, lower };

// A bound series: drawn as render::LineStyle::bound, in the one colour of its side that every
// figure uses (upper reddish, lower purplish, both lighter than the data).
render::Series bound_series(Bound side, std::string name, std::span<const double> t,
                            std::span<const double> y);

}  // namespace tss::plots
