// Qt key events as the X11-style key codes and key symbol names VTK's interactor styles expect
// ("Left", "Return", "BackSpace", "a", ...), so VTK bindings work the same under Qt.
#pragma once

#include <QString>
#include <string>

class QKeyEvent;

namespace meshwire::ui {

struct KeyInfo {
  char keyCode = 0;    // the ASCII character the key types, 0 for none (arrows, modifiers)
  std::string keySym;  // X11 keysym name; empty for keys VTK has no name for
};

// The key symbol for a Qt::Key, given the text the key typed (used for printable keys).
std::string vtkKeySym(int qtKey, const QString& text);

KeyInfo vtkKeyInfo(const QKeyEvent& event);

}  // namespace meshwire::ui
