// Seed-drag benchmark of the desktop app: a livewire feature with its middle seed about 100
// edges from each neighbour is dragged by synthesised mouse moves; each move re-routes live.
#pragma once

#include <nlohmann/json.hpp>

namespace meshwire::ui {
class AppController;
}

namespace meshwire::app {

// The mesh must be shown with its fields computed. Times `moves` drag steps (document edit and
// scene geometry, render excluded) and returns the median and p90 in milliseconds.
nlohmann::json runDragBench(ui::AppController& controller, int moves);

}  // namespace meshwire::app
