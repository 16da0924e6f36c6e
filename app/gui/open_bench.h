// Open-to-first-hover benchmark of the desktop app: open a mesh file, wait for its fields,
// place a seed and hover a second vertex, and time until that hover returns a path.
#pragma once

#include <QString>
#include <chrono>
#include <nlohmann/json.hpp>

namespace meshwire::ui {
class AppController;
}

namespace meshwire::app {

// `seedFileId` and `hoverFileId` are file vertex ids (the CLI bench walk's ends). Times are
// milliseconds since `start` (taken at the top of main); the hover is a livewire one. The
// JSON has "error" on a failure.
nlohmann::json runOpenBench(ui::AppController& controller, const QString& path,
                            long long seedFileId, long long hoverFileId,
                            std::chrono::steady_clock::time_point start);

}  // namespace meshwire::app
