// The log panel: a read-only text view of every LogSink message (app and VTK), newest last.
#pragma once

#include <QPlainTextEdit>

#include "ui/log/log_sink.h"

namespace meshwire::ui {

class LogPanel : public QPlainTextEdit {
  Q_OBJECT

 public:
  explicit LogPanel(QWidget* parent = nullptr);

 public slots:
  void appendMessage(meshwire::ui::LogSink::Level level, const QString& text);
};

}  // namespace meshwire::ui
