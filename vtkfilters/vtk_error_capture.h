// Turns VTK's own error messages (reader, writer and the objects they create) into text a
// caller can rethrow with the file name, instead of noise on stderr (clear messages).
#pragma once

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkObject;
class vtkOutputWindow;
class vtkCallbackCommand;

namespace meshwire::vtk {

// While alive: VTK errors and warnings from observed objects, and everything sent to the
// global vtkOutputWindow (parsers and arrays report there), are collected, not printed.
// Not thread-safe (the output window is process-wide); readers run on one thread at a time.
class ScopedVtkErrorCapture {
 public:
  ScopedVtkErrorCapture();
  ~ScopedVtkErrorCapture();
  ScopedVtkErrorCapture(const ScopedVtkErrorCapture&) = delete;
  ScopedVtkErrorCapture& operator=(const ScopedVtkErrorCapture&) = delete;

  // Adds an error and warning observer to `object` (kept until the capture ends).
  void observe(vtkObject* object);
  bool hasErrors() const { return !errors_.empty(); }
  // The errors so far, one per line, VTK's "ERROR: In file, line ..." prefixes stripped.
  std::string errorText() const;
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  static void onEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData);
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkSmartPointer<vtkOutputWindow> window_;
  vtkSmartPointer<vtkCallbackCommand> callback_;
  std::vector<std::pair<vtkSmartPointer<vtkObject>, unsigned long>> observed_;
  int previousVerbosity_ = 0;

  friend class CapturingOutputWindow;
};

// VTK's message without its "ERROR: In /path/file.cxx, line 123\nvtkXReader (0x...): " prefix.
std::string stripVtkPrefix(const std::string& message);

}  // namespace meshwire::vtk
