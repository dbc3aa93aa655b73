#pragma once
// The phase-plane figure of a scaled scenario (docs/tss.md#phase-plane): u' against u for the
// references and runs of simulation/phase_plane.hpp, with each one's motion time in its legend.

#include <filesystem>
#include <string>

#include "render/figure.hpp"
#include "simulation/phase_plane.hpp"

namespace tss::plots {

// The figure points into `plane`, which must outlive it.
render::Figure phase_plane_figure(const simulation::PhasePlane& plane, const std::string& title);

// The figure as a PNG (phase-plane-<name>), at a page figure's width.
void write_phase_plane_figure(const simulation::PhasePlane& plane, const std::string& title,
                              const std::filesystem::path& out);

}  // namespace tss::plots
