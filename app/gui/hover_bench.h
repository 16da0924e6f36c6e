// Hover benchmark of the desktop app (README, performance): synthesised mouse moves along a
// path on the shown mesh, timing mouse-move -> updated path geometry (render excluded).
#pragma once

#include <nlohmann/json.hpp>

namespace meshwire::ui {
class AppController;
}

namespace meshwire::app {

// The mesh must be shown with its fields computed. Walks `moves` cursor steps, one vertex a
// step, along the length-only path between two far-apart visible vertices, for livewire and
// livelane, and renders a few frames. Returns medians in milliseconds.
nlohmann::json runHoverBench(ui::AppController& controller, int moves);

}  // namespace meshwire::app
