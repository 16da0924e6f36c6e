#include "ui/view/key_sym.h"

#include <QKeyEvent>
#include <Qt>
#include <utility>

namespace meshwire::ui {

namespace {

// Keys with names in X11's keysymdef.h (VTK's names on every platform).
constexpr std::pair<int, const char*> kNamedKeys[] = {
    {Qt::Key_Backspace, "BackSpace"},
    {Qt::Key_Tab, "Tab"},
    {Qt::Key_Backtab, "Tab"},
    {Qt::Key_Return, "Return"},
    {Qt::Key_Enter, "KP_Enter"},
    {Qt::Key_Escape, "Escape"},
    {Qt::Key_Space, "space"},
    {Qt::Key_Delete, "Delete"},
    {Qt::Key_Insert, "Insert"},
    {Qt::Key_Pause, "Pause"},
    {Qt::Key_Print, "Print"},
    {Qt::Key_Home, "Home"},
    {Qt::Key_End, "End"},
    {Qt::Key_Left, "Left"},
    {Qt::Key_Up, "Up"},
    {Qt::Key_Right, "Right"},
    {Qt::Key_Down, "Down"},
    {Qt::Key_PageUp, "Prior"},
    {Qt::Key_PageDown, "Next"},
    {Qt::Key_Shift, "Shift_L"},
    {Qt::Key_Control, "Control_L"},
    {Qt::Key_Alt, "Alt_L"},
    {Qt::Key_Meta, "Meta_L"},
    {Qt::Key_CapsLock, "Caps_Lock"},
    {Qt::Key_NumLock, "Num_Lock"},
    {Qt::Key_ScrollLock, "Scroll_Lock"},
    {Qt::Key_Help, "Help"},
    {Qt::Key_Menu, "Menu"},
    {Qt::Key_F1, "F1"},
    {Qt::Key_F2, "F2"},
    {Qt::Key_F3, "F3"},
    {Qt::Key_F4, "F4"},
    {Qt::Key_F5, "F5"},
    {Qt::Key_F6, "F6"},
    {Qt::Key_F7, "F7"},
    {Qt::Key_F8, "F8"},
    {Qt::Key_F9, "F9"},
    {Qt::Key_F10, "F10"},
    {Qt::Key_F11, "F11"},
    {Qt::Key_F12, "F12"},
    {Qt::Key_Exclam, "exclam"},
    {Qt::Key_QuoteDbl, "quotedbl"},
    {Qt::Key_NumberSign, "numbersign"},
    {Qt::Key_Dollar, "dollar"},
    {Qt::Key_Percent, "percent"},
    {Qt::Key_Ampersand, "ampersand"},
    {Qt::Key_Apostrophe, "apostrophe"},
    {Qt::Key_ParenLeft, "parenleft"},
    {Qt::Key_ParenRight, "parenright"},
    {Qt::Key_Asterisk, "asterisk"},
    {Qt::Key_Plus, "plus"},
    {Qt::Key_Comma, "comma"},
    {Qt::Key_Minus, "minus"},
    {Qt::Key_Period, "period"},
    {Qt::Key_Slash, "slash"},
    {Qt::Key_Colon, "colon"},
    {Qt::Key_Semicolon, "semicolon"},
    {Qt::Key_Less, "less"},
    {Qt::Key_Equal, "equal"},
    {Qt::Key_Greater, "greater"},
    {Qt::Key_Question, "question"},
    {Qt::Key_At, "at"},
    {Qt::Key_BracketLeft, "bracketleft"},
    {Qt::Key_Backslash, "backslash"},
    {Qt::Key_BracketRight, "bracketright"},
    {Qt::Key_Underscore, "underscore"},
    {Qt::Key_QuoteLeft, "grave"},
    {Qt::Key_BraceLeft, "braceleft"},
    {Qt::Key_BraceRight, "braceright"},
    {Qt::Key_AsciiTilde, "asciitilde"},
    {Qt::Key_Bar, "bar"},
    {Qt::Key_AsciiCircum, "asciicircum"},
};

}  // namespace

std::string vtkKeySym(int qtKey, const QString& text) {
  for (const auto& [key, name] : kNamedKeys) {
    if (key == qtKey) {
      return name;
    }
  }
  // Letters and digits are their own keysym, in the case typed ("a" or "A").
  if (text.size() == 1 && text[0].isLetterOrNumber() && text[0].unicode() < 128) {
    return text.toStdString();
  }
  if (qtKey >= Qt::Key_A && qtKey <= Qt::Key_Z) {
    return std::string(1, static_cast<char>('a' + (qtKey - Qt::Key_A)));
  }
  if (qtKey >= Qt::Key_0 && qtKey <= Qt::Key_9) {
    return std::string(1, static_cast<char>('0' + (qtKey - Qt::Key_0)));
  }
  return {};
}

KeyInfo vtkKeyInfo(const QKeyEvent& event) {
  KeyInfo info;
  info.keySym = vtkKeySym(event.key(), event.text());
  const QString text = event.text();
  if (text.size() == 1 && text[0].unicode() < 128) {
    info.keyCode = static_cast<char>(text[0].unicode());
  }
  return info;
}

}  // namespace meshwire::ui
