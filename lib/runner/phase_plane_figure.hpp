#pragma once
// The phase-plane figure of a scaled scenario (docs/tss.md#phase-plane): u' against u for the
// references and runs of simulation/phase_plane.hpp, with each one's motion time in its legend.

#include <string>

#include "render/figure.hpp"
#include "simulation/phase_plane.hpp"

namespace tss::runner {

// The figure points into `plane`, which must outlive it.
render::Figure phase_plane_figure(const simulation::PhasePlane& plane, const std::string& title);

}  // namespace tss::runner
