#include "ui/log/vtk_log_output_window.h"

#include <vtkObjectFactory.h>

#include <QString>

#include "ui/log/log_sink.h"

namespace meshwire::ui {

vtkStandardNewMacro(VtkLogOutputWindow);

void VtkLogOutputWindow::DisplayText(const char* text) {
  if (text == nullptr) {
    return;
  }
  LogSink::Level level = LogSink::Level::Info;
  switch (GetCurrentMessageType()) {
    case MESSAGE_TYPE_ERROR:
      level = LogSink::Level::Error;
      break;
    case MESSAGE_TYPE_WARNING:
    case MESSAGE_TYPE_GENERIC_WARNING:
      level = LogSink::Level::Warning;
      break;
    case MESSAGE_TYPE_DEBUG:
      level = LogSink::Level::Debug;
      break;
    case MESSAGE_TYPE_TEXT:
      break;
  }
  LogSink::instance().post(level, QString::fromLocal8Bit(text));
}

}  // namespace meshwire::ui
