#include "ui/log/log_panel.h"

#include <QFontDatabase>

namespace meshwire::ui {

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
  setReadOnly(true);
  setMaximumBlockCount(5000);
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  for (const LogSink::Entry& entry : LogSink::instance().history()) {
    appendMessage(entry.level, entry.text);
  }
  // Queued: a message posted during a VTK render or from a worker thread is shown later, from
  // the event loop, never re-entering a widget mid-paint.
  connect(&LogSink::instance(), &LogSink::message, this, &LogPanel::appendMessage,
          Qt::QueuedConnection);
}

void LogPanel::appendMessage(LogSink::Level level, const QString& text) {
  appendPlainText(QStringLiteral("[") + levelName(level) + QStringLiteral("] ") + text);
}

}  // namespace meshwire::ui
