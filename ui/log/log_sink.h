// The application's one logging sink: app code and VTK's own messages (through a
// vtkOutputWindow subclass) end up in the log panel and on stderr.
#pragma once

#include <QMutex>
#include <QObject>
#include <QString>
#include <QStringList>
#include <deque>
#include <utility>

namespace meshwire::ui {

class LogSink : public QObject {
  Q_OBJECT

 public:
  enum class Level { Debug, Info, Warning, Error };
  Q_ENUM(Level)

  struct Entry {
    Level level;
    QString text;
  };

  // Process-wide, created on first use in the thread that first calls it (the GUI thread).
  static LogSink& instance();

  // Thread-safe. Echoes Info and above to stderr, then emits message(); panels connect to it
  // with a queued connection so a message raised inside a render never touches a widget there.
  void post(Level level, const QString& text);

  // The most recent messages (at most historyLimit()), oldest first: a panel created after a
  // message was posted still shows it.
  std::deque<Entry> history() const;
  static constexpr std::size_t historyLimit() { return 1000; }

  void setEchoToStderr(bool echo);

 signals:
  void message(meshwire::ui::LogSink::Level level, const QString& text);

 private:
  LogSink() = default;

  mutable QMutex mutex_;
  std::deque<Entry> history_;
  bool echo_ = true;
};

// "warning", "error", ...: the prefix the panel and stderr show.
QString levelName(LogSink::Level level);

// Makes VTK's vtkOutputWindow instance one that posts to LogSink (idempotent). Call once from
// the GUI thread before VTK can print anything.
void installVtkLogRouting();

}  // namespace meshwire::ui
