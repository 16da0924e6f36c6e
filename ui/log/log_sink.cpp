#include "ui/log/log_sink.h"

#include <vtkLogger.h>
#include <vtkNew.h>

#include <QMutexLocker>
#include <cstdio>

#include "ui/log/vtk_log_output_window.h"

namespace meshwire::ui {

LogSink& LogSink::instance() {
  static LogSink* sink = new LogSink();  // never destroyed: VTK may still log at exit
  return *sink;
}

QString levelName(LogSink::Level level) {
  switch (level) {
    case LogSink::Level::Debug:
      return QStringLiteral("debug");
    case LogSink::Level::Info:
      return QStringLiteral("info");
    case LogSink::Level::Warning:
      return QStringLiteral("warning");
    case LogSink::Level::Error:
      return QStringLiteral("error");
  }
  return QStringLiteral("info");
}

void LogSink::post(Level level, const QString& text) {
  const QString trimmed = text.trimmed();
  bool echo = false;
  {
    QMutexLocker lock(&mutex_);
    history_.push_back({level, trimmed});
    while (history_.size() > historyLimit()) {
      history_.pop_front();
    }
    echo = echo_;
  }
  if (echo && level != Level::Debug) {
    const QByteArray line = (QStringLiteral("meshwire: ") + levelName(level) +
                             QStringLiteral(": ") + trimmed + QLatin1Char('\n'))
                                .toLocal8Bit();
    std::fputs(line.constData(), stderr);
  }
  emit message(level, trimmed);
}

std::deque<LogSink::Entry> LogSink::history() const {
  QMutexLocker lock(&mutex_);
  return history_;
}

void LogSink::setEchoToStderr(bool echo) {
  QMutexLocker lock(&mutex_);
  echo_ = echo;
}

void installVtkLogRouting() {
  if (VtkLogOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance()) != nullptr) {
    return;
  }
  vtkNew<VtkLogOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  // VTK's macros also print through vtkLogger; LogSink already echoes them to stderr once.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

}  // namespace meshwire::ui
