// A vtkOutputWindow that posts VTK's own errors, warnings and text to LogSink (F3D's pattern),
// so they reach the log panel and stderr instead of a separate VTK console.
#pragma once

#include <vtkOutputWindow.h>

namespace meshwire::ui {

class VtkLogOutputWindow : public vtkOutputWindow {
 public:
  static VtkLogOutputWindow* New();
  vtkTypeMacro(VtkLogOutputWindow, vtkOutputWindow)

      void DisplayText(const char* text) override;

  VtkLogOutputWindow(const VtkLogOutputWindow&) = delete;
  VtkLogOutputWindow& operator=(const VtkLogOutputWindow&) = delete;

 protected:
  VtkLogOutputWindow() = default;
  ~VtkLogOutputWindow() override = default;
};

}  // namespace meshwire::ui
